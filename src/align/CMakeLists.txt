# Sources of the align module (headers in include/dancepro/align/).
target_sources(dancepro PRIVATE
)
