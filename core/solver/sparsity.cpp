#include "core/solver/sparsity.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/base/error.h"

namespace railflex::solver {

SparsityPattern SparsityPattern::dense(int n) {
  SparsityPattern p;
  p.n_ = n;
  p.column_start_.resize(n + 1);
  p.rows_.resize(static_cast<size_t>(n) * n);
  for (int j = 0; j <= n; ++j) p.column_start_[j] = j * n;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) p.rows_[static_cast<size_t>(j) * n + i] = i;
  return p;
}

SparsityPattern SparsityPattern::fromEntries(int n, const std::vector<std::pair<int, int>>& entries) {
  std::vector<std::pair<int, int>> by_column;  // (column, row)
  by_column.reserve(entries.size());
  for (const auto& [row, column] : entries) {
    if (row < 0 || row >= n || column < 0 || column >= n) {
      throw SystemError(fmt::format("sparsity pattern: entry ({}, {}) outside the {} x {} matrix", row, column, n, n));
    }
    by_column.emplace_back(column, row);
  }
  std::sort(by_column.begin(), by_column.end());
  by_column.erase(std::unique(by_column.begin(), by_column.end()), by_column.end());
  SparsityPattern p;
  p.n_ = n;
  p.column_start_.assign(n + 1, 0);
  p.rows_.reserve(by_column.size());
  for (const auto& [column, row] : by_column) {
    ++p.column_start_[column + 1];
    p.rows_.push_back(row);
  }
  for (int j = 0; j < n; ++j) p.column_start_[j + 1] += p.column_start_[j];
  return p;
}

bool SparsityPattern::contains(int row, int column) const {
  if (column < 0 || column >= n_) return false;
  const auto first = rows_.begin() + column_start_[column], last = rows_.begin() + column_start_[column + 1];
  return std::binary_search(first, last, row);
}

SparsityPattern SparsityPattern::withDiagonal() const {
  std::vector<std::pair<int, int>> entries;
  entries.reserve(rows_.size() + n_);
  for (int j = 0; j < n_; ++j) {
    for (int k = column_start_[j]; k < column_start_[j + 1]; ++k) entries.emplace_back(rows_[k], j);
    entries.emplace_back(j, j);
  }
  return fromEntries(n_, entries);
}

namespace {

// Row-wise view: for each row the columns with an entry in it.
void rowsToColumns(const SparsityPattern& p, std::vector<int>& row_start, std::vector<int>& columns) {
  const int n = p.size();
  row_start.assign(n + 1, 0);
  for (int r : p.rows()) ++row_start[r + 1];
  for (int i = 0; i < n; ++i) row_start[i + 1] += row_start[i];
  columns.resize(p.rows().size());
  std::vector<int> fill(row_start.begin(), row_start.end() - 1);
  for (int j = 0; j < n; ++j)
    for (int k = p.columnStart()[j]; k < p.columnStart()[j + 1]; ++k) columns[fill[p.rows()[k]]++] = j;
}

}  // namespace

ColumnColouring colourColumns(const SparsityPattern& pattern) {
  const int n = pattern.size();
  std::vector<int> row_start, row_columns;
  rowsToColumns(pattern, row_start, row_columns);
  ColumnColouring c;
  c.colour.assign(n, -1);
  // used_by[g] == j: group g holds a column that shares a row with column j.
  std::vector<int> used_by(n + 1, -1);
  for (int j = 0; j < n; ++j) {
    for (int k = pattern.columnStart()[j]; k < pattern.columnStart()[j + 1]; ++k) {
      const int r = pattern.rows()[k];
      for (int m = row_start[r]; m < row_start[r + 1]; ++m) {
        const int g = c.colour[row_columns[m]];
        if (g >= 0) used_by[g] = j;
      }
    }
    int g = 0;
    while (used_by[g] == j) ++g;
    c.colour[j] = g;
    c.groups = std::max(c.groups, g + 1);
  }
  return c;
}

bool isValidColouring(const SparsityPattern& pattern, const ColumnColouring& colouring) {
  const int n = pattern.size();
  if (static_cast<int>(colouring.colour.size()) != n) return false;
  // For each group, every row is hit at most once.
  std::vector<int> hit(static_cast<size_t>(n) * std::max(colouring.groups, 1), 0);
  for (int j = 0; j < n; ++j) {
    const int g = colouring.colour[j];
    if (g < 0 || g >= colouring.groups) return false;
    for (int k = pattern.columnStart()[j]; k < pattern.columnStart()[j + 1]; ++k)
      if (++hit[static_cast<size_t>(g) * n + pattern.rows()[k]] > 1) return false;
  }
  return true;
}

}  // namespace railflex::solver
