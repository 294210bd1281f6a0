#pragma once
// Structural sparsity of a Jacobian (which entries may be non-zero) in compressed-column form, and
// the column colouring of Curtis, Powell and Reid (1974) that lets a finite-difference Jacobian
// perturb many columns in one evaluation.
#include <utility>
#include <vector>

namespace railflex::solver {

class SparsityPattern {
 public:
  SparsityPattern() = default;
  // All n x n entries.
  static SparsityPattern dense(int n);
  // From (row, column) pairs; duplicates are merged. Throws SystemError on an index outside [0, n).
  static SparsityPattern fromEntries(int n, const std::vector<std::pair<int, int>>& entries);

  int size() const { return n_; }
  bool empty() const { return n_ == 0; }
  long nonZeros() const { return static_cast<long>(rows_.size()); }
  // Entries of column j are rows()[columnStart()[j] .. columnStart()[j + 1]), sorted ascending.
  const std::vector<int>& columnStart() const { return column_start_; }
  const std::vector<int>& rows() const { return rows_; }
  bool contains(int row, int column) const;
  // The same pattern with the diagonal added (Newton matrices alpha I - J need it).
  SparsityPattern withDiagonal() const;

 private:
  int n_ = 0;
  std::vector<int> column_start_{0};
  std::vector<int> rows_;
};

// Groups of structurally orthogonal columns: no two columns of a group have an entry in the same row.
struct ColumnColouring {
  std::vector<int> colour;  // group of each column
  int groups = 0;
};

// Curtis-Powell-Reid greedy colouring: columns in natural order, each gets the lowest group none of
// whose columns shares a row with it. O(sum over rows of (entries in the row)^2) at worst.
ColumnColouring colourColumns(const SparsityPattern& pattern);

// True when no two columns of a group share a row (for tests and assertions).
bool isValidColouring(const SparsityPattern& pattern, const ColumnColouring& colouring);

}  // namespace railflex::solver
