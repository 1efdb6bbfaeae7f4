# The YAML helpers of every config/ loader.
naoloop_test(config_tests SOURCES yaml_fields_test.cpp LIBS naoloop_config LABELS unit)
