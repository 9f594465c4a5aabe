mrmp_add_test(viz_obstacles_test SOURCES obstacles_test.cpp LIBS mrmp::viz)
mrmp_add_test(viz_footprint_test SOURCES footprint_test.cpp LIBS mrmp::viz)
mrmp_add_test(viz_roadmap_drawing_test SOURCES roadmap_drawing_test.cpp LIBS mrmp::viz)
mrmp_add_test(viz_plan_conflicts_test SOURCES plan_conflicts_test.cpp LIBS mrmp::viz)
mrmp_add_test(viz_scene_builder_test SOURCES scene_builder_test.cpp LIBS mrmp::viz)
mrmp_add_test(viz_writers_test SOURCES writers_test.cpp LIBS mrmp::viz nlohmann_json::nlohmann_json)

# The pages in a real browser: headless Chromium driven by scripts/browser-check.py (skipped,
# exit code 77, where Chromium is not installed or does not start).
find_program(MRMP_PYTHON3 python3)
if(MRMP_PYTHON3)
  add_test(NAME viz_browser
           COMMAND ${MRMP_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/render-browser-test.py
                   --mrmp $<TARGET_FILE:mrmp_cli> --source ${PROJECT_SOURCE_DIR}
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(viz_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
