# The localization processes: the field feature service.
add_subdirectory(feature_detection)
