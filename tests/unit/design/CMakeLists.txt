# DESIGN.md's include rules, checked on the tree (tools/check_includes.py),
# and the checker shown to catch breaks in a small tree made to break them.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME include_rules
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_includes.py ${PROJECT_SOURCE_DIR})
set_tests_properties(include_rules PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "include rules: 0 break\\(s\\)")
add_test(NAME include_rules_find_breaks
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_includes.py
          ${PROJECT_SOURCE_DIR}/tests/data/include_rules)
set_tests_properties(include_rules_find_breaks PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "engine/passes/broken.cpp:1: passes/ includes engine/scene/camera.hpp.*game/broken.cpp:1: <GLFW/glfw3.h> outside its room.*game/broken.cpp:2: game/ includes tools/cli.hpp.*include rules: 3 break")
