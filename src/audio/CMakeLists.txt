# Sources of the audio module (headers in include/dancepro/audio/).
target_sources(dancepro PRIVATE
)
