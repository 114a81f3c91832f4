couplet_add_unit_test(NAME test-util SOURCES SuggestTest.cpp TableWriterTest.cpp)
