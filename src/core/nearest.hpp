#pragma once
// The nearest of a set of names to a misspelt one, for "did you mean ..." messages.
#include <string>
#include <string_view>
#include <vector>

namespace fracdem::core {

std::size_t edit_distance(std::string_view a, std::string_view b);
/// The candidate closest to `name`, or empty when none is reasonably close.
std::string nearest(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace fracdem::core
