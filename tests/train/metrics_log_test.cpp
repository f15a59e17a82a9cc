#include "dancepro/train/metrics_log.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::train {
namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(MetricsLog, WritesOneRowPerEpochWithColumnsInOrderOfAppearance) {
  const auto path = test::output_dir("metrics_rows") / "metrics.csv";
  MetricsLog log(path);
  log.append({"align", 1, 10, 1.5, {{"train_loss", 0.75}}});
  log.append({"align", 2, 20, 3.0, {{"train_loss", 0.5}, {"val_time_error", 21.125}}});
  EXPECT_EQ(read(path),
            "stage,epoch,step,seconds,train_loss,val_time_error\n"
            "align,1,10,1.5,0.75,\n"
            "align,2,20,3,0.5,21.125\n");
}

TEST(MetricsLog, ResumeKeepsTheRowsUpToTheCheckpointsEpoch) {
  const auto path = test::output_dir("metrics_resume") / "metrics.csv";
  {
    MetricsLog log(path);
    for (int e = 1; e <= 4; ++e) log.append({"enhance", e, 10 * e, e * 1.0, {{"train_loss", 1.0 / e}}});
  }
  MetricsLog again(path);
  again.resume(2);  // the run was killed after epoch 4 but its last checkpoint was at epoch 2
  ASSERT_EQ(again.rows().size(), 2u);
  again.append({"enhance", 3, 30, 3.0, {{"train_loss", 0.3}}});
  EXPECT_EQ(read(path),
            "stage,epoch,step,seconds,train_loss\n"
            "enhance,1,10,1,1\n"
            "enhance,2,20,2,0.5\n"
            "enhance,3,30,3,0.3\n");
}

TEST(MetricsLog, ValuesReadBackExactly) {
  const auto path = test::output_dir("metrics_exact") / "metrics.csv";
  const double v = 0.1 + 0.2;
  MetricsLog(path).append({"align", 1, 1, 0.0, {{"x", v}}});
  MetricsLog again(path);
  again.resume(10);
  EXPECT_EQ(again.rows()[0].values[0].second, v);
}

TEST(MetricsLog, AForeignFileIsAnError) {
  const auto path = test::output_dir("metrics_foreign") / "metrics.csv";
  std::ofstream(path) << "a,b\n1,2\n";
  MetricsLog log(path);
  EXPECT_THROW(log.resume(5), Error);
}

}  // namespace
}  // namespace dancepro::train
