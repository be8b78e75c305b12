# lc3sim_module(NAME SOURCES ... DEPENDS ... PRIVATE_DEPENDS ... [EXPORT SET]):
# a static library lc3sim_NAME with the alias lc3sim::NAME; its public headers are
# include/lc3sim/NAME/. With EXPORT, `cmake --install` also installs the library and those
# headers, exported as lc3sim::NAME in the package's export set SET (cmake/Lc3simInstall.cmake).
function(lc3sim_module name)
  cmake_parse_arguments(ARG "" "EXPORT" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(lc3sim_${name} STATIC ${ARG_SOURCES})
  add_library(lc3sim::${name} ALIAS lc3sim_${name})
  # Position-independent, so that an installed library can go into a user's shared library.
  set_target_properties(lc3sim_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(lc3sim_${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_features(lc3sim_${name} PUBLIC cxx_std_17)
  # The public structs hold fixed-size Eigen members, whose alignment (so every struct's
  # layout) Eigen takes from the instruction set, and dynamic ones allocated in the library
  # and freed in the user's inline code, whose allocator Eigen picks by the flags too
  # (-mavx, -march=native, -fsanitize=address). Pinned here and for every user (the
  # exported targets, lc3sim.pc): the values Eigen chooses on x86-64 without such flags, so
  # lc3sim's own code is the same.
  target_compile_definitions(lc3sim_${name} PUBLIC EIGEN_MAX_ALIGN_BYTES=16
                                                   EIGEN_MALLOC_ALREADY_ALIGNED=1)
  target_link_libraries(lc3sim_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  lc3sim_warnings(lc3sim_${name})
  if(ARG_EXPORT)
    install(TARGETS lc3sim_${name} EXPORT ${ARG_EXPORT} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/lc3sim/${name}
            DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lc3sim)
  endif()
endfunction()

function(lc3sim_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(LC3SIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# lc3sim_test(NAME SOURCES ... DEPENDS ...): one GoogleTest executable registered with CTest.
function(lc3sim_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/test/support/temp_root.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${name} PRIVATE
    LC3SIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LC3SIM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  lc3sim_warnings(${name})
  # Under the sanitizers, third-party caches (fonts, Mesa) are not reported as leaks.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/test/lsan.supp")
endfunction()
