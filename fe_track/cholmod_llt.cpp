#include "fe_track/cholmod_llt.hpp"

#include <algorithm>

namespace vti::fe {

CholmodLLT::~CholmodLLT() {
  // Before the base class's cholmod_finish: the blocks belong to its cholmod_common.
  for (cholmod_dense** d : {&x_, &y_, &e_})
    if (*d) cholmod_free_dense(d, &cholmod());
}

bool CholmodLLT::solve_into(const double* b, double* x) {
  const auto n = static_cast<std::size_t>(m_cholmodFactor->n);
  cholmod_dense rhs{};  // a view of b: CHOLMOD only reads it
  rhs.nrow = rhs.d = n;
  rhs.ncol = 1;
  rhs.nzmax = n;
  rhs.x = const_cast<double*>(b);
  rhs.xtype = CHOLMOD_REAL;
  rhs.dtype = CHOLMOD_DOUBLE;
  if (!cholmod_solve2(CHOLMOD_A, m_cholmodFactor, &rhs, nullptr, &x_, nullptr, &y_, &e_,
                      &cholmod()))
    return false;
  const double* solution = static_cast<const double*>(x_->x);
  std::copy(solution, solution + n, x);
  return true;
}

}  // namespace vti::fe
