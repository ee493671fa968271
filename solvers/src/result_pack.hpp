// A MilpResult as bytes, for the child process that runs Cbc (child.hpp).
#pragma once

#include <optional>
#include <string>

#include "spaplan/solvers/milp.hpp"

namespace spaplan::solvers::detail {

std::string pack_result(const MilpResult& r);
// nullopt when the bytes are not a whole packed result.
std::optional<MilpResult> unpack_result(const std::string& bytes);

}  // namespace spaplan::solvers::detail
