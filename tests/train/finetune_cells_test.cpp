#include "dancepro/train/finetune_cells.hpp"

#include <gtest/gtest.h>

#include "../data/synthetic_dances.hpp"
#include "support/test_paths.hpp"

namespace dancepro::train {
namespace {

TEST(FinetuneCells, AreReusedOnlyForTheSameCopiesAndMethod) {
  const data::TrainingSet set = data::prepare_training_set(data::synthetic::dance_set({40, 30}, 1, 2), 1);
  const data::TrainingSet other = data::prepare_training_set(data::synthetic::dance_set({40}, 1, 2), 1);
  const std::vector<BestMatches> matches = {std::vector<std::int64_t>(40, 3), std::vector<std::int64_t>(30, 29)};
  const auto path = test::output_dir("finetune_cells") / "finetune_paths.safetensors";
  write_cells(path, cells_of(matches), set, "align.safetensors", "best_match");
  const auto back = read_cells(path, set, "best_match");
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(matches_of(*back), matches);
  EXPECT_FALSE(read_cells(path, set, "dtw").has_value());         // another method: computed anew
  EXPECT_FALSE(read_cells(path, other, "best_match").has_value());  // other copies
  EXPECT_FALSE(read_cells(path.parent_path() / "absent.safetensors", set, "dtw").has_value());
}

}  // namespace
}  // namespace dancepro::train
