#pragma once
// The square grid's eight symmetries (rotations and mirror images, the dihedral group
// D4), as they act on cells and on moves. The worlds' rules are the same in every
// image: edges map to edges, the scouts still move in id order, an item is still eaten
// where a scout steps on it. So a state's optimal joint actions map to the optimal
// joint actions of its image, and an imitation learner may learn from all eight.
#include <array>

#include "gs/base/geometry.h"

namespace gs {

class GridSymmetry {
 public:
  // m: how (row, col) offsets from the grid's centre map, a signed permutation matrix.
  constexpr GridSymmetry(int m00, int m01, int m10, int m11) : m_{{m00, m01}, {m10, m11}} {}

  Cell map(Cell c, int grid) const {
    // Offsets from the centre, doubled so that an even grid's centre is a lattice point.
    const int r = 2 * c.row - (grid - 1), k = 2 * c.col - (grid - 1);
    const int r2 = m_[0][0] * r + m_[0][1] * k, k2 = m_[1][0] * r + m_[1][1] * k;
    return Cell{static_cast<uint8_t>((r2 + grid - 1) / 2), static_cast<uint8_t>((k2 + grid - 1) / 2)};
  }
  Action map(Action a) const {
    static constexpr int kRow[] = {-1, 0, 0, 1, 0}, kCol[] = {0, -1, 1, 0, 0};
    const int i = static_cast<int>(a);
    const int r = m_[0][0] * kRow[i] + m_[0][1] * kCol[i], k = m_[1][0] * kRow[i] + m_[1][1] * kCol[i];
    for (int j = 0; j < kActionCount; ++j)
      if (kRow[j] == r && kCol[j] == k) return action_from_index(j);
    return Action::Stay;  // unreachable: a signed permutation maps a move to a move
  }

 private:
  int m_[2][2];
};

// The identity first.
inline constexpr std::array<GridSymmetry, 8> kGridSymmetries{
    GridSymmetry{1, 0, 0, 1},  GridSymmetry{0, -1, 1, 0},  GridSymmetry{-1, 0, 0, -1}, GridSymmetry{0, 1, -1, 0},
    GridSymmetry{-1, 0, 0, 1}, GridSymmetry{1, 0, 0, -1},  GridSymmetry{0, 1, 1, 0},   GridSymmetry{0, -1, -1, 0}};

}  // namespace gs
