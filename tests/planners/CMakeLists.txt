rtplan_add_test(rtplan_planners_test SOURCES
  conformance_test.cpp
  fmt_star_test.cpp
  rrt_star_test.cpp
)
