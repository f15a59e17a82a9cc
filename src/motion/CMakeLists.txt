# Sources of the motion module (headers in include/dancepro/motion/).
dancepro_layer(motion DEPENDS io)
target_sources(dancepro_motion PRIVATE
  bvh_file.cpp
  bvh_text_cursor.cpp
  bvh_reader.cpp
  bvh_frames_reader.cpp
  bvh_writer.cpp
  skeleton.cpp
  motion.cpp
  rotations.cpp
  forward_kinematics.cpp
  canonical.cpp
  canonical_rig.cpp
  joint_map.cpp
  bone_directions.cpp
  motion_features.cpp
  rotations_from_directions.cpp
  jacobian_ik.cpp
  resample.cpp
  foot_lock.cpp
)
# The joint map presets ship in the source tree (configs/skeletons/, joint_map.hpp).
set_source_files_properties(joint_map.cpp PROPERTIES
  COMPILE_DEFINITIONS DANCEPRO_SKELETON_PRESET_DIR="${PROJECT_SOURCE_DIR}/configs/skeletons")
target_link_libraries(dancepro_motion PUBLIC Eigen3::Eigen PRIVATE yaml-cpp::yaml-cpp)
