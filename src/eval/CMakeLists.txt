# Sources of the eval module (headers in include/dancepro/eval/).
target_sources(dancepro PRIVATE
)
