# The localization processes: the field feature service and the self-localization.
add_subdirectory(feature_detection)  # naoloop-field-features
add_subdirectory(self_localization)  # naoloop-localization
