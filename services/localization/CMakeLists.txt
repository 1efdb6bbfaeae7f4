# The localization process: naoloop-localization.
add_subdirectory(self_localization)
