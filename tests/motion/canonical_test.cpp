#include "dancepro/motion/canonical.hpp"

#include <gtest/gtest.h>

#include "support/float_tolerance.hpp"

#include "dancepro/io/error.hpp"
#include "dancepro/motion/skeleton.hpp"
#include "kinematics_fixtures.hpp"

namespace dancepro::motion {
namespace {

TEST(Canonical, ParentsPrecedeTheirChildren) {
  EXPECT_EQ(kCanonicalParents[0], -1);
  for (int c = 1; c < kCanonicalJointCount; ++c) {
    EXPECT_GE(kCanonicalParents[c], 0);
    EXPECT_LT(kCanonicalParents[c], c);
  }
}

TEST(Canonical, RoleIndexFindsEachName) {
  for (int c = 0; c < kCanonicalJointCount; ++c)
    EXPECT_EQ(canonical_role_index(kCanonicalRoles[c]), c);
  EXPECT_EQ(canonical_role_index("tail"), -1);
}

TEST(Canonical, AistppBoneLengthsAreTheDesignTable) {
  // DESIGN §5.1, column ℓ.
  const Skeleton skeleton = skeleton_from_bvh(read_bvh(test::first_shared_dance()));
  const BoneLengths lengths = canonical_bone_lengths(skeleton, kAistppCanonicalJoints);
  const double table[] = {0,      2.2819, 6.3958, 7.3389, 2.0230, 2.2819, 6.3958,
                          7.3389, 2.0230, 1.9633, 1.9509, 1.6357, 1.6842, 3.1977,
                          5.45,   3.45,   0.75,   3.1977, 5.45,   3.45,   0.75};
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    // Tolerance: the table gives 4 decimals (±0.5e-4); a length is a 3-term norm of the file's
    // 6-decimal offsets, exact to a few roundings.
    EXPECT_NEAR(lengths[c], table[c], 0.5e-4 + dancepro::test::rounding_bound(8, {4}, dancepro::test::kFloat64Roundoff))
        << kCanonicalRoles[c];
  }
}

TEST(Canonical, SelectCanonicalPicksTheRowsInCanonicalOrder) {
  std::vector<Eigen::Vector3d> values;
  for (int t = 0; t < 2; ++t) {
    for (int j = 0; j < 27; ++j) values.emplace_back(t, j, 0);
  }
  const auto selected = select_canonical(values, 27, kAistppCanonicalJoints);
  ASSERT_EQ(selected.size(), 42u);
  for (int t = 0; t < 2; ++t) {
    for (int c = 0; c < kCanonicalJointCount; ++c) {
      EXPECT_EQ(selected[t * 21 + c], Eigen::Vector3d(t, kAistppCanonicalJoints[c], 0));
    }
  }
  EXPECT_THROW(select_canonical(std::span(values).first(30), 27, kAistppCanonicalJoints), Error);
}

}  // namespace
}  // namespace dancepro::motion
