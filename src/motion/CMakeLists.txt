# Sources of the motion module (headers in include/dancepro/motion/).
target_sources(dancepro PRIVATE
  bvh_file.cpp
  bvh_text_cursor.cpp
  bvh_reader.cpp
  bvh_frames_reader.cpp
  bvh_writer.cpp
)
