#include "fe_track/force_balance_rows.hpp"

#include <stdexcept>

namespace vti::fe {

namespace {
using RowMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;
}

ForceBalanceRows::ForceBalanceRows(const Eigen::SparseMatrix<double>& M,
                                   const Eigen::SparseMatrix<double>& C,
                                   const Eigen::SparseMatrix<double>& K)
    : n_(static_cast<int>(K.rows())) {
  if (M.rows() != n_ || M.cols() != n_ || C.rows() != n_ || C.cols() != n_ || K.cols() != n_)
    throw std::invalid_argument("ForceBalanceRows: M, C and K must be square and of one size");
  RowMat Mr = M, Kr = K, Cr = C;  // the same values, stored by rows (columns sorted)
  Mr.makeCompressed();
  Kr.makeCompressed();
  Cr.makeCompressed();
  mk_start_.assign(1, 0);
  mk_start_.reserve(static_cast<std::size_t>(n_) + 1);
  for (int i = 0; i < n_; ++i) {
    // Merge the two sorted rows.
    RowMat::InnerIterator m(Mr, i), k(Kr, i);
    while (m || k) {
      const bool take_m = m && (!k || m.index() <= k.index());
      const bool take_k = k && (!m || k.index() <= m.index());
      mk_col_.push_back(static_cast<int>(take_m ? m.index() : k.index()));
      m_.push_back(take_m ? m.value() : 0.0);
      k_.push_back(take_k ? k.value() : 0.0);
      if (take_m) ++m;
      if (take_k) ++k;
    }
    mk_start_.push_back(static_cast<int>(mk_col_.size()));
  }
  c_start_.assign(Cr.outerIndexPtr(), Cr.outerIndexPtr() + n_ + 1);
  c_col_.assign(Cr.innerIndexPtr(), Cr.innerIndexPtr() + Cr.nonZeros());
  c_.assign(Cr.valuePtr(), Cr.valuePtr() + Cr.nonZeros());
}

}  // namespace vti::fe
