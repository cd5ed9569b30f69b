# The cohort workflow (workflow/Snakefile) run as a researcher runs it, on synthetic subjects
# that make_cohort writes: locally with Snakemake, and through a single-node Slurm cluster
# started in a temporary folder (slurm_cluster.py). Each test skips, printing why, when its
# tools are missing: snakemake (packaging/debian-packages.txt), or slurm-wlm and munge, which
# only CI installs (.ci/cluster-packages.txt), as users' machines need no cluster daemons.
add_executable(make_cohort make_cohort.cpp)
target_link_libraries(make_cohort PRIVATE pf_test_stretched_box pf_io_mesh pf_io_project
  pf_warnings)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(test
    CohortWorkflow.test_runs_locally_and_reruns_only_what_failed
    CohortWorkflow.test_a_killed_run_finishes_only_the_rest
    CohortWorkflow.test_a_broken_manifest_names_its_line
    SlurmWorkflow.test_runs_on_a_single_node_cluster)
  add_test(NAME ${test}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_cohort_workflow.py ${test})
  set_tests_properties(${test} PROPERTIES
    LABELS cohort SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "PLASTICFIT_CLI=$<TARGET_FILE:plasticfit-cli>;MAKE_COHORT=$<TARGET_FILE:make_cohort>;PLASTICFIT_SOURCE_DIR=${PROJECT_SOURCE_DIR};PLASTICFIT_TEST_OUTPUT=${PLASTICFIT_TEST_OUTPUT}/cohort")
endforeach()
