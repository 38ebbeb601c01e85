// The processes of a run (comm/comm.hpp): MPI where the build has it, this process alone otherwise.
#include "comm/comm.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#ifdef FRACDEM_HAVE_MPI
#include <mpi.h>
#endif

namespace fracdem::comm {

struct Comm::Handle {
#ifdef FRACDEM_HAVE_MPI
  MPI_Comm comm = MPI_COMM_NULL;
#endif
};

Comm::Comm() = default;

#ifdef FRACDEM_HAVE_MPI
namespace {
MPI_Comm of(const std::shared_ptr<const Comm::Handle>& h) { return h ? h->comm : MPI_COMM_NULL; }
}  // namespace
#endif

core::ExactSum Comm::sum(const core::ExactSum& mine) const {
  if (size_ == 1) return mine;
#ifdef FRACDEM_HAVE_MPI
  // carried words are below 2^32 each: summed over up to 2^29 processes they leave room for 2^28 more terms
  // (of_words)
  const core::ExactSum::Words w = mine.carried_words();
  core::ExactSum::Words total{};
  MPI_Allreduce(w.data(), total.data(), static_cast<int>(w.size()), MPI_INT64_T, MPI_SUM, of(handle_));
  double special = mine.special(), specials = 0.0;  // infinities and NaN: their sum has no order to it
  MPI_Allreduce(&special, &specials, 1, MPI_DOUBLE, MPI_SUM, of(handle_));
  return core::ExactSum::of_words(total, specials);
#else
  return mine;
#endif
}

void Comm::sum(std::vector<core::ExactSum>& mine) const {
  if (size_ == 1 || mine.empty()) return;
#ifdef FRACDEM_HAVE_MPI
  constexpr std::size_t kW = core::ExactSum::kWords;
  const std::size_t n = mine.size();
  std::vector<std::int64_t> words(n * kW);
  std::vector<double> specials(n);
  for (std::size_t q = 0; q < n; ++q) {
    const core::ExactSum::Words w = mine[q].carried_words();
    std::copy(w.begin(), w.end(), words.begin() + static_cast<std::ptrdiff_t>(q * kW));
    specials[q] = mine[q].special();
  }
  MPI_Allreduce(MPI_IN_PLACE, words.data(), static_cast<int>(words.size()), MPI_INT64_T, MPI_SUM, of(handle_));
  MPI_Allreduce(MPI_IN_PLACE, specials.data(), static_cast<int>(n), MPI_DOUBLE, MPI_SUM, of(handle_));
  for (std::size_t q = 0; q < n; ++q) {
    core::ExactSum::Words w;
    std::copy_n(words.begin() + static_cast<std::ptrdiff_t>(q * kW), kW, w.begin());
    mine[q] = core::ExactSum::of_words(w, specials[q]);
  }
#endif
}

std::int64_t Comm::sum(std::int64_t mine) const {
#ifdef FRACDEM_HAVE_MPI
  if (size_ > 1) {
    std::int64_t total = 0;
    MPI_Allreduce(&mine, &total, 1, MPI_INT64_T, MPI_SUM, of(handle_));
    return total;
  }
#endif
  return mine;
}

void Comm::sum(std::vector<std::int64_t>& mine) const {
#ifdef FRACDEM_HAVE_MPI
  if (size_ > 1 && !mine.empty())
    MPI_Allreduce(MPI_IN_PLACE, mine.data(), static_cast<int>(mine.size()), MPI_INT64_T, MPI_SUM, of(handle_));
#else
  (void)mine;
#endif
}

void Comm::max(std::vector<double>& mine) const {
#ifdef FRACDEM_HAVE_MPI
  if (size_ > 1 && !mine.empty())
    MPI_Allreduce(MPI_IN_PLACE, mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, MPI_MAX, of(handle_));
#else
  (void)mine;
#endif
}

double Comm::max(double mine) const {
#ifdef FRACDEM_HAVE_MPI
  if (size_ > 1) {
    double top = mine;
    MPI_Allreduce(&mine, &top, 1, MPI_DOUBLE, MPI_MAX, of(handle_));
    return top;
  }
#endif
  return mine;
}

bool Comm::any(bool mine) const { return sum(std::int64_t{mine ? 1 : 0}) > 0; }

void Comm::any(std::vector<std::uint8_t>& flags) const {
#ifdef FRACDEM_HAVE_MPI
  if (size_ > 1)
    MPI_Allreduce(MPI_IN_PLACE, flags.data(), static_cast<int>(flags.size()), MPI_UINT8_T, MPI_BOR, of(handle_));
#else
  (void)flags;
#endif
}

#ifdef FRACDEM_HAVE_MPI
namespace {
// MPI counts are ints: a message longer than that is refused, not cut
int count_of(std::int64_t n) {
  if (n > std::numeric_limits<int>::max()) throw std::length_error("a message between processes beyond 2 GiB");
  return static_cast<int>(n);
}
}  // namespace
#endif

std::vector<std::string> Comm::gather(const std::string& mine) const {
  if (size_ == 1) return {mine};
#ifdef FRACDEM_HAVE_MPI
  const auto n = static_cast<std::int64_t>(mine.size());
  std::vector<std::int64_t> sizes(root() ? static_cast<std::size_t>(size_) : 0);
  MPI_Gather(&n, 1, MPI_INT64_T, sizes.data(), 1, MPI_INT64_T, 0, of(handle_));
  std::vector<std::string> out;
  if (root()) {
    out.resize(static_cast<std::size_t>(size_));
    out[0] = mine;
    for (int r = 1; r < size_; ++r) {
      out[r].resize(static_cast<std::size_t>(sizes[r]));
      MPI_Recv(out[r].data(), count_of(sizes[r]), MPI_BYTE, r, 0, of(handle_), MPI_STATUS_IGNORE);
    }
  } else {
    MPI_Send(mine.data(), count_of(n), MPI_BYTE, 0, 0, of(handle_));
  }
  return out;
#else
  return {mine};
#endif
}

std::vector<std::string> Comm::exchange(std::vector<std::string> to) const {
  if (to.size() != static_cast<std::size_t>(size_)) throw std::invalid_argument("exchange: one message per process");
  if (size_ == 1) return to;
  std::vector<std::size_t> sizes(to.size(), 0);
#ifdef FRACDEM_HAVE_MPI
  const auto n = static_cast<std::size_t>(size_);
  std::vector<std::int64_t> out_sizes(n), in_sizes(n);
  for (std::size_t r = 0; r < n; ++r) out_sizes[r] = static_cast<std::int64_t>(to[r].size());
  MPI_Alltoall(out_sizes.data(), 1, MPI_INT64_T, in_sizes.data(), 1, MPI_INT64_T, of(handle_));
  for (std::size_t r = 0; r < n; ++r) sizes[r] = static_cast<std::size_t>(in_sizes[r]);
#endif
  std::vector<std::string> in;
  exchange(to, in, sizes);
  in[static_cast<std::size_t>(rank_)] = std::move(to[static_cast<std::size_t>(rank_)]);
  return in;
}

void Comm::exchange(const std::vector<std::string>& to, std::vector<std::string>& in,
                    const std::vector<std::size_t>& sizes) const {
  if (to.size() != static_cast<std::size_t>(size_) || sizes.size() != to.size())
    throw std::invalid_argument("exchange: one message per process");
  in.resize(to.size());
  if (size_ == 1) return;
#ifdef FRACDEM_HAVE_MPI
  const auto n = static_cast<std::size_t>(size_);
  std::vector<MPI_Request> requests;
  requests.reserve(2 * n);
  for (std::size_t r = 0; r < n; ++r) {
    if (static_cast<int>(r) == rank_) continue;
    in[r].resize(sizes[r]);
    if (sizes[r] > 0)
      MPI_Irecv(in[r].data(), count_of(static_cast<std::int64_t>(sizes[r])), MPI_BYTE, static_cast<int>(r), 1,
                of(handle_), &requests.emplace_back());
  }
  for (std::size_t r = 0; r < n; ++r)
    if (static_cast<int>(r) != rank_ && !to[r].empty())
      MPI_Isend(to[r].data(), count_of(static_cast<std::int64_t>(to[r].size())), MPI_BYTE, static_cast<int>(r), 1,
                of(handle_), &requests.emplace_back());
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
#else
  (void)sizes;
#endif
}

std::string Comm::broadcast(const std::string& from_root) const {
  if (size_ == 1) return from_root;
#ifdef FRACDEM_HAVE_MPI
  auto n = static_cast<std::int64_t>(from_root.size());
  MPI_Bcast(&n, 1, MPI_INT64_T, 0, of(handle_));
  std::string out = root() ? from_root : std::string(static_cast<std::size_t>(n), '\0');
  MPI_Bcast(out.data(), count_of(n), MPI_BYTE, 0, of(handle_));
  return out;
#else
  return from_root;
#endif
}

void Comm::barrier() const {
#ifdef FRACDEM_HAVE_MPI
  if (size_ > 1) MPI_Barrier(of(handle_));
#endif
}

int Session::launched_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "SLURM_PROCID"})
    if (const char* v = std::getenv(name)) return std::atoi(v);
  return 0;
}

int Session::launched() {
  // OpenMPI's launcher, PMI's (MPICH's hydra) and Slurm's srun (inside a job step only) say how
  // many they started
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"})
    if (const char* v = std::getenv(name)) {
      const int n = std::atoi(v);
      if (n > 0) return n;
    }
  return 1;
}

bool Session::built_with_mpi() {
#ifdef FRACDEM_HAVE_MPI
  return true;
#else
  return false;
#endif
}

Session::Session(int& argc, char**& argv) {
#ifdef FRACDEM_HAVE_MPI
  // only under a launcher: a plain `fracdem` does not start MPI (nor its daemons)
  if (launched() <= 1 && !std::getenv("OMPI_COMM_WORLD_RANK") && !std::getenv("PMI_RANK")) return;
  // OpenMP threads, MPI called from the main one only (what MPI gives beyond single is all it needs:
  // no call is made while other threads run)
  int provided = 0;
  if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI did not start");
  started_ = true;
  auto h = std::make_shared<Comm::Handle>();
  h->comm = MPI_COMM_WORLD;
  MPI_Comm_rank(h->comm, &world_.rank_);
  MPI_Comm_size(h->comm, &world_.size_);
  world_.handle_ = std::move(h);
#else
  (void)argc, (void)argv;
#endif
}

Session::~Session() {
#ifdef FRACDEM_HAVE_MPI
  if (started_) MPI_Finalize();
#endif
}

}  // namespace fracdem::comm
