# The solver layer on textbook models, one backend at a time.
spaplan_add_test(test_solvers SOURCES test_milp.cpp test_nlp.cpp test_sigint.cpp LIBS spaplan::solvers)
# The child process behind Cbc's hard deadline: a private part of solvers/.
spaplan_add_test(test_solvers_child SOURCES test_child.cpp LIBS spaplan::solvers)
target_include_directories(test_solvers_child PRIVATE ${PROJECT_SOURCE_DIR}/solvers/src)
