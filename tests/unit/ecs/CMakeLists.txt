fovea_add_gtest(ecs_tests LABEL unit SOURCES
  entity_test.cpp
  view_test.cpp
  deferred_changes_test.cpp
  resource_test.cpp)
