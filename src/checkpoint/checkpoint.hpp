#pragma once
// Checkpoints: the whole State, every contact's history included, and the outputs' record, in a
// versioned binary file with a checksum (format in docs/scenario.md). Reading one checks the
// magic, version, length, checksum, internal consistency, and that it belongs to this Model.
#include <cstdint>
#include <string>

#include "fracdem/model.hpp"
#include "fracdem/state.hpp"
#include "output/output.hpp"

namespace fracdem::io {

constexpr std::uint32_t kCheckpointVersion = 5;

/// A digest of everything in the Model that shapes the results (not the run's end, outputs or
/// neighbour settings): a checkpoint resumes only with the model it was written from.
std::uint64_t model_fingerprint(const Model& m);

struct Checkpoint {
  State state;
  OutputRecord output;
  double next_checkpoint = 0.0;  // s
};

/// Serialise to bytes, or write atomically (through a temporary file renamed over `path`, the body
/// streamed: a large State is not held twice).
std::string encode_checkpoint(const Model& m, const State& st, const OutputRecord& output = {},
                              double next_checkpoint = 0.0);
std::string encode_checkpoint(const Model& m, const Checkpoint& ck);
void write_checkpoint(const std::string& path, const Model& m, const State& st, const OutputRecord& output,
                      double next_checkpoint);
/// Throws InputError (one diagnostic naming the file and what is wrong).
Checkpoint read_checkpoint(const std::string& path, const Model& m);
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& path, const Model& m);

}  // namespace fracdem::io
