include(GoogleTest)

# Suites whose tests all read one run made once per process (a function-local static in the
# test file): each is one ctest entry running the whole suite, so the run is made once instead
# of once per test process (ctest runs each discovered test in its own process).
set(FSI_SHARED_RUN_SUITES ChannelFlag HydrostaticValidation StiffAluminiumBaffle)

# One executable per folder; every test_*.cpp in it is picked up.
function(fsi_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(shared "")
  foreach(suite ${FSI_SHARED_RUN_SUITES})
    foreach(source ${sources})
      file(STRINGS ${source} hits REGEX "^TEST\\(${suite},")
      if(hits)
        list(APPEND shared ${suite})
        break()
      endif()
    endforeach()
  endforeach()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FSI_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  if(shared)
    list(JOIN shared ".*:" excluded)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${excluded}.*"
                         PROPERTIES LABELS ${dir})
    foreach(suite ${shared})
      add_test(NAME ${suite}.AllOnOneRun COMMAND ${name} --gtest_filter=${suite}.*)
      set_tests_properties(${suite}.AllOnOneRun PROPERTIES LABELS ${dir})
    endforeach()
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${dir})
  endif()
endfunction()

fsi_test_suite(sph_unit_tests unit sph)
if(TARGET fluid_core)
  fsi_test_suite(fluid_tests fluid fluid_core sph)
endif()
if(TARGET solid_core)
  fsi_test_suite(solid_tests solid solid_core sph)
endif()
if(TARGET coupler_core)
  fsi_test_suite(coupler_tests coupler coupler_core)
endif()
# Validation tests run the solver binaries as a user would.
if(TARGET fluid_tests AND TARGET fluid_solver)
  add_dependencies(fluid_tests fluid_solver)
endif()
# Coupled runs through the broker: real processes over real ZeroMQ sockets.
if(TARGET fsi AND TARGET fluid_solver AND TARGET solid_solver)
  fsi_test_suite(coupled_tests coupled sph solid_core fluid_core)
  if(TARGET coupled_tests)
    add_dependencies(coupled_tests fsi fluid_solver solid_solver)
  endif()
endif()
# `fsi study`: unit tests of its metrics and analysis, and studies run through the fsi binary.
if(TARGET fsi_study)
  fsi_test_suite(study_tests study fsi_study)
  if(TARGET study_tests AND TARGET fsi AND TARGET fluid_solver)
    add_dependencies(study_tests fsi fluid_solver)
  endif()
endif()
# Suites that run the solver binaries and `fsi`: the stability suite (label `stability`, hard
# cases) and checkpoint/restart (label `restart`: the container, and runs killed and resumed).
if(TARGET fsi AND TARGET fluid_solver AND TARGET solid_solver)
  foreach(suite stability restart)
    fsi_test_suite(${suite}_tests ${suite} sph nlohmann_json::nlohmann_json)
    if(TARGET ${suite}_tests)
      add_dependencies(${suite}_tests fsi fluid_solver solid_solver)
    endif()
  endforeach()
endif()
# Bad input (label `badinput`): scenes, command lines and output folders refused before anything
# runs, with exit code 2 and a message naming what and where. Faults (label `faults`): runs
# ended by signals, dead participants or a vanished output folder, each leaving `aborted`
# summaries that say why.
if(TARGET fsi AND TARGET fluid_solver AND TARGET solid_solver)
  fsi_test_suite(badinput_tests badinput sph nlohmann_json::nlohmann_json)
  fsi_test_suite(faults_tests faults sph nlohmann_json::nlohmann_json coupler_core)
  foreach(suite badinput_tests faults_tests)
    if(TARGET ${suite})
      add_dependencies(${suite} fsi fluid_solver solid_solver)
      if(TARGET fsi_test_participant)
        add_dependencies(${suite} fsi_test_participant)
      endif()
    endif()
  endforeach()
endif()
# Outside solvers in the solid's seat (label `external`): the C++ example built against the
# installed participant package, the Python client and the Python beam. They need the Python
# package assembled in the build tree (python/CMakeLists.txt).
if(TARGET fsi AND TARGET fluid_solver AND TARGET solid_solver AND TARGET fsi_python_package)
  fsi_test_suite(external_tests external sph coupler_mapping nlohmann_json::nlohmann_json)
  target_compile_definitions(external_tests PRIVATE
    FSI_PYTHON_PACKAGE_DIR="${FSI_PYTHON_PACKAGE_DIR}")
  add_dependencies(external_tests fsi fluid_solver solid_solver fsi_python_package)
  if(TARGET fsi_test_participant)
    add_dependencies(external_tests fsi_test_participant)
  endif()
  foreach(script test_python_participant test_beam_static)
    add_test(NAME external.${script}
             COMMAND /usr/bin/python3 -m unittest -v ${script}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/external)
    set_tests_properties(external.${script} PROPERTIES LABELS external TIMEOUT 120
      ENVIRONMENT "PYTHONPATH=${FSI_PYTHON_PACKAGE_DIR};FSI_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  endforeach()
endif()
