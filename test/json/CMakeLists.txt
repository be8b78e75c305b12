lc3sim_test(json_test
  SOURCES json_reader_test.cpp
  DEPENDS lc3sim::json)
