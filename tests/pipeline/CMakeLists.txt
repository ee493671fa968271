spaplan_add_test(test_pipeline SOURCES test_registry.cpp LIBS spaplan_app_lib fmt::fmt)
