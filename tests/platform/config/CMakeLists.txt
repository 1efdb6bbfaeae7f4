# The YAML helpers, the XML text check and every config/ loader: bad files raise InputError naming the file and the field;
# the code's defaults are the shipped files' values.
# The XML text check, with urdfdom's TinyXML beside it to show the fault the check exists for.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
naoloop_test(config_tests
  SOURCES yaml_fields_test.cpp json_integer_test.cpp loaders_test.cpp shipped_defaults_test.cpp xml_text_test.cpp
  LIBS naoloop_config naoloop_pose_planning naoloop_vision naoloop_rig naoloop_offsets PkgConfig::TINYXML
  LABELS unit)
