#pragma once
// Cells and moves of the square grid: the rules every party may know. Scouts use
// these to dead-reckon; they carry no world state.
#include <cmath>
#include <cstdint>
#include <optional>

namespace gs {

struct Cell {
  uint8_t row = 0;
  uint8_t col = 0;
  friend bool operator==(Cell a, Cell b) { return a.row == b.row && a.col == b.col; }
  friend bool operator!=(Cell a, Cell b) { return !(a == b); }
};

// The seed's action numbering; it is also the index of the DQN's output.
enum class Action : uint8_t { Up = 0, Left = 1, Right = 2, Down = 3, Stay = 4 };
constexpr int kActionCount = 5;

constexpr Action action_from_index(int i) { return static_cast<Action>(i); }
constexpr int action_index(Action a) { return static_cast<int>(a); }
const char* action_name(Action a);

constexpr int row_delta(Action a) {
  return a == Action::Up ? -1 : a == Action::Down ? 1 : 0;
}
constexpr int col_delta(Action a) {
  return a == Action::Left ? -1 : a == Action::Right ? 1 : 0;
}

// The cell an action leads to on a grid of side `grid`, or nothing if it leaves it.
inline std::optional<Cell> moved(Cell from, Action a, int grid) {
  const int r = from.row + row_delta(a);
  const int c = from.col + col_delta(a);
  if (r < 0 || c < 0 || r >= grid || c >= grid) return std::nullopt;
  return Cell{static_cast<uint8_t>(r), static_cast<uint8_t>(c)};
}

inline double euclidean(Cell a, Cell b) {
  const double dr = a.row - b.row;
  const double dc = a.col - b.col;
  return std::sqrt(dr * dr + dc * dc);
}

}  // namespace gs
