#pragma once
// The uniform square lattice (theory.md §4).  Points sit at cell centres.  Every
// per-point field is a dense array over the grid plus a ghost pad one stencil
// radius wide, so the neighbour of cell c at offset o is simply c + lin[o]:
// the stencil loops need no index lists.  Cells outside the body are Void.
// The pad also leaves room for ghost layers when a lattice is later split
// into subdomains.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pdsim/util/vec2.hpp"

namespace pdsim {

enum class PointKind : std::uint8_t { Void = 0, Material = 1, Fictitious = 2 };

class Grid {
 public:
  Grid() = default;
  // nx, ny: cells including fictitious layers; origin: centre of cell (0, 0)
  // of the whole lattice.  A subdomain's grid (docs/mpi.md "Subdomains")
  // holds the rows from global row row0 on: its positions are those of the
  // whole lattice, bit for bit (origin + global index * dx).
  Grid(int nx, int ny, int pad, double dx, Vec2 origin, int row0 = 0);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int pad() const { return pad_; }
  std::ptrdiff_t stride() const { return stride_; }
  double dx() const { return dx_; }
  Vec2 origin() const { return origin_; }
  // The row of the whole lattice that row 0 of this grid is.
  int row0() const { return row0_; }
  int global_row(std::ptrdiff_t c) const { return j_of(c) + row0_; }
  std::size_t cells() const { return kind_.size(); }  // including the pad

  std::ptrdiff_t index(int i, int j) const { return (i + pad_) + static_cast<std::ptrdiff_t>(j + pad_) * stride_; }
  int i_of(std::ptrdiff_t c) const { return static_cast<int>(c % stride_) - pad_; }
  int j_of(std::ptrdiff_t c) const { return static_cast<int>(c / stride_) - pad_; }
  Vec2 position(int i, int j) const { return {origin_.x + i * dx_, origin_.y + (j + row0_) * dx_}; }
  Vec2 position(std::ptrdiff_t c) const { return position(i_of(c), j_of(c)); }
  bool inside(int i, int j) const { return i >= 0 && i < nx_ && j >= 0 && j < ny_; }

  PointKind kind(std::ptrdiff_t c) const { return static_cast<PointKind>(kind_[c]); }
  bool exists(std::ptrdiff_t c) const { return kind_[c] != 0; }
  void set_kind(std::ptrdiff_t c, PointKind k) { kind_[c] = static_cast<std::uint8_t>(k); }
  const std::uint8_t* kinds() const { return kind_.data(); }

  // Existing points in row-major order (the order of every point list).
  std::vector<std::ptrdiff_t> points() const;
  std::size_t count(PointKind k) const;

 private:
  int nx_ = 0, ny_ = 0, pad_ = 0, row0_ = 0;
  std::ptrdiff_t stride_ = 0;
  double dx_ = 1.0;
  Vec2 origin_{};
  std::vector<std::uint8_t> kind_;
};

}  // namespace pdsim
