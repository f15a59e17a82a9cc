# Sources of the train module (headers in include/dancepro/train/).
target_sources(dancepro_torch PRIVATE
)
