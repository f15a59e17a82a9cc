# Sources of the motion module (headers in include/dancepro/motion/).
target_sources(dancepro PRIVATE
)
