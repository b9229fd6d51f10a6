# Unit tests (GoogleTest, with MPI where needed) and case tests (cpm runs checked by Python).
# The case tests read HDF5 with h5py and XDMF with meshio: Debian's python3 has them.
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(MPIEXEC_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)

add_library(cpm_test_main STATIC unit/mpi_main.cpp)
target_link_libraries(cpm_test_main PUBLIC cpm_io GTest::gtest)

function(cpm_unit name)
  add_executable(${name} unit/${name}.cpp)
  target_link_libraries(${name} PRIVATE cpm_test_main)
endfunction()

# name, ranks...
function(cpm_mpi_test exe)
  foreach(n ${ARGN})
    add_test(NAME ${exe}_np${n}
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -n ${n} $<TARGET_FILE:${exe}>)
    set_tests_properties(${exe}_np${n} PROPERTIES ENVIRONMENT "${MPIEXEC_ENV}" LABELS "unit")
  endforeach()
endfunction()

cpm_unit(test_wls)
cpm_mpi_test(test_wls 1)
cpm_unit(test_neighbors)
cpm_mpi_test(test_neighbors 1)
cpm_unit(test_free_surface)
cpm_mpi_test(test_free_surface 1)
cpm_unit(test_enclosed_voids)
cpm_mpi_test(test_enclosed_voids 1 2 4)
cpm_unit(test_config)
cpm_mpi_test(test_config 1)
cpm_unit(test_parallel)
cpm_mpi_test(test_parallel 1 2 4)
cpm_unit(test_ppe)
cpm_mpi_test(test_ppe 1 2 4)

# Case tests: run cpm on a YAML under tests/cases and check its outputs with a Python script.
set(CPM_CASE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cases)
function(cpm_case name script)
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
                   --cpm $<TARGET_FILE:cpm> --mpiexec ${MPIEXEC_EXECUTABLE}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/work/${name} ${ARGN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${MPIEXEC_ENV}" LABELS "case")
endfunction()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cases_list.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cases_list.cmake)
endif()

cpm_unit(test_goring)
cpm_mpi_test(test_goring 1)
cpm_unit(test_output_files)
cpm_mpi_test(test_output_files 1)
cpm_unit(test_surface_gauge)
cpm_mpi_test(test_surface_gauge 1 2 4)
cpm_unit(test_collision)
cpm_mpi_test(test_collision 1)
cpm_unit(test_k_epsilon)
cpm_mpi_test(test_k_epsilon 1)

# Post-processing scripts checked on synthetic outputs whose answer is known.
foreach(script gauge_crests surface_roughness disorder_map breakwater_study sweep openfoam_reference)
  add_test(NAME script_${script}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_${script}.py)
  set_tests_properties(script_${script} PROPERTIES LABELS "script")
endforeach()
