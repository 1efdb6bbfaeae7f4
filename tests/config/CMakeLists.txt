# The YAML helpers and every config/ loader: bad files raise InputError naming the file and the field;
# the code's defaults are the shipped files' values.
naoloop_test(config_tests
  SOURCES yaml_fields_test.cpp json_integer_test.cpp loaders_test.cpp shipped_defaults_test.cpp
  LIBS naoloop_config naoloop_planning naoloop_vision naoloop_sim naoloop_offsets
  LABELS unit)
