# Sources of the augment module (headers in include/dancepro/augment/).
target_sources(dancepro PRIVATE
)
