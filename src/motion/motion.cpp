// Motion ↔ BvhFile: Euler channels in file order to quaternions and back, with continuous angles.
#include "dancepro/motion/motion.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <numbers>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/rotations.hpp"

namespace dancepro::motion {
namespace {

constexpr double kRadiansPerDegree = std::numbers::pi / 180;

// Where one joint's channels sit in a frame row.
struct JointChannels {
  std::vector<int> rotation_axes;     // in file order
  std::vector<int> rotation_columns;  // the row index of each
  std::vector<int> position_axes;
  std::vector<int> position_columns;
};

std::vector<JointChannels> channel_layout(const BvhFile& bvh) {
  std::vector<JointChannels> layout(bvh.joints.size());
  int column = 0;
  for (std::size_t j = 0; j < bvh.joints.size(); ++j) {
    for (const ChannelType channel : bvh.joints[j].channels) {
      auto& axes = is_rotation(channel) ? layout[j].rotation_axes : layout[j].position_axes;
      auto& columns =
          is_rotation(channel) ? layout[j].rotation_columns : layout[j].position_columns;
      axes.push_back(axis_of(channel));
      columns.push_back(column++);
    }
  }
  return layout;
}

// The Euler order used to write a joint's rotation channels: theirs when there are three, else
// the order that starts with them and continues with the missing axes in x, y, z order.
EulerOrder writing_order(const std::vector<int>& axes) {
  std::array<int, 3> order{};
  std::size_t n = 0;
  for (const int axis : axes) order[n++] = axis;
  for (int axis = 0; axis < 3 && n < 3; ++axis) {
    if (std::find(axes.begin(), axes.end(), axis) == axes.end()) order[n++] = axis;
  }
  return *euler_order_of_axes(order[0], order[1], order[2]);
}

}  // namespace

Motion motion_from_bvh(const BvhFile& bvh) {
  Motion motion;
  motion.skeleton = skeleton_from_bvh(bvh);
  motion.fps = bvh.fps();
  if (bvh.frame_count > INT_MAX) throw Error("the BVH has too many frames for a motion");
  motion.frames = static_cast<int>(bvh.frame_count);
  const int joints = motion.joint_count();
  const std::vector<JointChannels> layout = channel_layout(bvh);
  motion.rotations.resize(static_cast<std::size_t>(motion.frames) * joints);
  motion.root_positions.resize(static_cast<std::size_t>(motion.frames));
  const bool translated = std::any_of(layout.begin() + 1, layout.end(),
                                      [](const JointChannels& joint) { return !joint.position_axes.empty(); });
  if (translated) motion.translations.resize(motion.rotations.size());
  const auto width = static_cast<std::size_t>(bvh.channel_count());
  for (int t = 0; t < motion.frames; ++t) {
    const double* row = bvh.values.data() + static_cast<std::size_t>(t) * width;
    for (int j = 0; j < joints; ++j) {
      const JointChannels& channels = layout[j];
      Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
      for (std::size_t c = 0; c < channels.rotation_axes.size(); ++c) {
        q *= axis_rotation(channels.rotation_axes[c],
                           row[channels.rotation_columns[c]] * kRadiansPerDegree);
      }
      motion.rotation(t, j) = q;
    }
    const auto position = [&](int j) {
      Eigen::Vector3d p = motion.skeleton.offsets[j];
      for (std::size_t c = 0; c < layout[j].position_axes.size(); ++c)
        p[layout[j].position_axes[c]] = row[layout[j].position_columns[c]];
      return p;
    };
    motion.root_positions[t] = position(0);
    if (translated) {
      motion.translations[motion.index(t, 0)] = motion.skeleton.offsets[0];
      for (int j = 1; j < joints; ++j) motion.translations[motion.index(t, j)] = position(j);
    }
  }
  return motion;
}

BvhFile bvh_from_motion(const Motion& motion, const BvhFile& layout) {
  if (static_cast<int>(layout.joints.size()) != motion.joint_count()) {
    throw Error("bvh_from_motion: the layout has " + std::to_string(layout.joints.size()) +
                " joints, the motion " + std::to_string(motion.joint_count()));
  }
  for (int j = 0; j < motion.joint_count(); ++j) {
    if (layout.joints[j].name != motion.skeleton.names[j]) {
      throw Error("bvh_from_motion: joint " + std::to_string(j) + " is '" + layout.joints[j].name +
                  "' in the layout but '" + motion.skeleton.names[j] + "' in the motion");
    }
  }
  BvhFile out;
  out.joints = layout.joints;
  out.frame_time = 1.0 / motion.fps;
  out.frame_count = motion.frames;
  const std::vector<JointChannels> channels = channel_layout(layout);
  const auto width = static_cast<std::size_t>(layout.channel_count());
  out.values.resize(static_cast<std::size_t>(motion.frames) * width);

  std::vector<EulerOrder> orders;
  for (const JointChannels& joint : channels) orders.push_back(writing_order(joint.rotation_axes));
  std::vector<Eigen::Vector3d> previous(channels.size());
  for (int t = 0; t < motion.frames; ++t) {
    double* row = out.values.data() + static_cast<std::size_t>(t) * width;
    for (int j = 0; j < motion.joint_count(); ++j) {
      const JointChannels& joint = channels[j];
      if (!joint.rotation_axes.empty()) {
        Eigen::Vector3d angles = euler_from_quaternion(motion.rotation(t, j), orders[j]);
        if (t > 0 && joint.rotation_axes.size() == 3) {
          angles = nearest_euler(angles, previous[j]);
        } else if (t > 0) {
          // The second Euler solution would move the dropped angles: only turn by 2π.
          for (int a = 0; a < 3; ++a) {
            angles[a] =
                previous[j][a] + std::remainder(angles[a] - previous[j][a], 2 * std::numbers::pi);
          }
        }
        previous[j] = angles;
        for (std::size_t c = 0; c < joint.rotation_axes.size(); ++c) {
          row[joint.rotation_columns[c]] = angles[static_cast<int>(c)] / kRadiansPerDegree;
        }
      }
      const Eigen::Vector3d& position = j == 0                        ? motion.root_positions[t]
                                        : motion.translations.empty() ? layout.joints[j].offset
                                                                      : motion.translations[motion.index(t, j)];
      for (std::size_t c = 0; c < joint.position_axes.size(); ++c) {
        row[joint.position_columns[c]] = position[joint.position_axes[c]];
      }
    }
  }
  return out;
}

}  // namespace dancepro::motion
