#include "result_pack.hpp"

#include "child.hpp"

namespace spaplan::solvers::detail {

std::string pack_result(const MilpResult& r) {
  detail::Packer p;
  p.i64(r.ok).str(r.message).i64(static_cast<long long>(r.status)).num(r.objective).num(r.bound).nums(r.solution);
  p.i64(r.start_valid).i64(r.start_accepted).i64(r.start_improved).num(r.cbc_start_objective);
  p.nums(r.row_duals).i64(r.nodes).num(r.seconds);
  return p.bytes();
}

std::optional<MilpResult> unpack_result(const std::string& bytes) {
  detail::Unpacker u(bytes);
  MilpResult r;
  r.ok = u.i64() != 0;
  r.message = u.str();
  r.status = static_cast<SolveStatus>(u.i64());
  r.objective = u.num();
  r.bound = u.num();
  r.solution = u.nums();
  r.start_valid = u.i64() != 0;
  r.start_accepted = u.i64() != 0;
  r.start_improved = u.i64() != 0;
  r.cbc_start_objective = u.num();
  r.row_duals = u.nums();
  r.nodes = u.i64();
  r.seconds = u.num();
  if (!u.ok()) return std::nullopt;
  return r;
}

}  // namespace spaplan::solvers::detail
