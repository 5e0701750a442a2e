#include "gs/base/grid_symmetry.h"

#include <gtest/gtest.h>

#include <set>

#include "gs/base/rng.h"
#include "gs/plan/expert.h"
#include "gs/world/world.h"

namespace gs {
namespace {

TEST(GridSymmetry, MapsCellsAndMovesAsRotationsAndMirrors) {
  const GridSymmetry& quarter = kGridSymmetries[1];
  EXPECT_EQ(quarter.map(Cell{0, 0}, 7), (Cell{6, 0}));  // a quarter turn anticlockwise
  EXPECT_EQ(quarter.map(Cell{0, 6}, 7), (Cell{0, 0}));
  EXPECT_EQ(quarter.map(Cell{3, 3}, 7), (Cell{3, 3}));
  EXPECT_EQ(quarter.map(Action::Up), Action::Left);
  EXPECT_EQ(quarter.map(Action::Stay), Action::Stay);
  const GridSymmetry& transpose = kGridSymmetries[6];
  EXPECT_EQ(transpose.map(Cell{1, 4}, 10), (Cell{4, 1}));
  EXPECT_EQ(transpose.map(Action::Left), Action::Up);
}

// Each of the eight is a bijection of the cells of odd and even grids, the eight are
// different, and a move maps as the cells do: map(moved(c, a)) = moved(map(c), map(a)).
TEST(GridSymmetry, EachIsABijectionThatCommutesWithMoving) {
  for (int grid : {3, 5, 7, 10}) {
    std::set<std::vector<int>> images;
    for (const GridSymmetry& g : kGridSymmetries) {
      std::set<int> cells;
      std::vector<int> image;
      for (int r = 0; r < grid; ++r)
        for (int c = 0; c < grid; ++c) {
          const Cell from{static_cast<uint8_t>(r), static_cast<uint8_t>(c)}, to = g.map(from, grid);
          ASSERT_LT(to.row, grid);
          ASSERT_LT(to.col, grid);
          cells.insert(to.row * grid + to.col);
          image.push_back(to.row * grid + to.col);
          for (int a = 0; a < kActionCount; ++a) {
            const auto moved_then_mapped = moved(from, action_from_index(a), grid);
            const auto mapped_then_moved = moved(to, g.map(action_from_index(a)), grid);
            ASSERT_EQ(moved_then_mapped.has_value(), mapped_then_moved.has_value());
            if (moved_then_mapped) EXPECT_EQ(g.map(*moved_then_mapped, grid), *mapped_then_moved);
          }
        }
      EXPECT_EQ(cells.size(), static_cast<size_t>(grid * grid));
      images.insert(image);
    }
    EXPECT_EQ(images.size(), 8u) << "grid " << grid;
  }
}

// What imitation's symmetries rely on: the optimal joint actions of a state's image
// are the images of the state's optimal joint actions.
TEST(GridSymmetry, MapsAStatesOptimalJointActionsToItsImagesOnes) {
  for (WorldSpec spec : {WorldSpec::finding_treat(), WorldSpec::spread()}) {
    Expert expert(spec);
    World world(spec);
    for (uint64_t e = 0; e < 30; ++e) {
      world.reset(episode_seed(SeedStream::Train, 9, e));
      const Placement now{world.guide(), world.scouts(), world.items()};
      const auto set = expert.optimal_joint_actions(now);
      for (const GridSymmetry& g : kGridSymmetries) {
        Placement image{g.map(now.guide, spec.grid), {}, {}};
        for (Cell c : now.scouts) image.scouts.push_back(g.map(c, spec.grid));
        for (Cell c : now.items) image.items.push_back(g.map(c, spec.grid));
        std::set<std::vector<Action>> mapped;
        for (auto joint : set) {
          for (Action& a : joint) a = g.map(a);
          mapped.insert(joint);
        }
        const auto image_set = expert.optimal_joint_actions(image);
        EXPECT_EQ(mapped, std::set<std::vector<Action>>(image_set.begin(), image_set.end())) << "episode " << e;
      }
    }
  }
}

}  // namespace
}  // namespace gs
