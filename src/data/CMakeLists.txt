# Sources of the data module (headers in include/dancepro/data/).
target_sources(dancepro_torch PRIVATE
)
