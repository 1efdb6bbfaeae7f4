naoloop_test(dds_tests
  SOURCES dds_options_test.cpp profiles_test.cpp pubsub_test.cpp participant_id_test.cpp
  LIBS naoloop_dds
  LABELS unit dds)

naoloop_test(dds_json_tests
  SOURCES json_views_test.cpp
  LIBS naoloop_dds_raw naoloop_dds
  LABELS unit dds)
