spaplan_add_test(test_pipeline SOURCES test_registry.cpp test_pipeline.cpp LIBS spaplan::pipeline fmt::fmt)
