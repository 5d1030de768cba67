# The malformed-input corpus (files written by generate_corpus.py), each case in a child process.
add_library(pedi_test_corpus STATIC corpus_case.cpp)
target_link_libraries(pedi_test_corpus PUBLIC pedipulation::pedipulation)
target_include_directories(pedi_test_corpus PUBLIC ${PROJECT_SOURCE_DIR}/tests)
pedi_add_gtest(test_input_corpus SOURCES test_input_corpus.cpp LIBS pedi_test_corpus)
