# Sources of the nn module (headers in include/dancepro/nn/).
target_sources(dancepro_torch PRIVATE
  device.cpp
)
