rtplan_add_test(rtplan_planners_test LIBS rtplan::conformance SOURCES
  conformance_test.cpp
  fmt_star_test.cpp
  rrt_star_test.cpp
  rt_fmt_test.cpp
  small_sort_test.cpp
  morton_order_test.cpp
  child_lists_test.cpp
  neighbor_lists_test.cpp
  reserve_test.cpp
  goal_sequence_planners_test.cpp
  rt_fmt_fidelity_test.cpp
  rt_fmt_safe_test.cpp
  rt_fmt_shortcut_test.cpp
  rt_fmt_time_check_test.cpp
  hard_cases_test.cpp
  rt_rrt_star_fidelity_test.cpp
  draw_order_test.cpp
  density_cap_test.cpp
)
# Multi-seed acceptance runs on the real scenes; skipped by the sanitizer preset.
rtplan_add_test(rtplan_rt_fmt_paper_test SOURCES rt_fmt_paper_test.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/rt_rrt_star_tests.cmake)
