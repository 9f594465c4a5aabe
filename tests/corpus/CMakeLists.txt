mrmp_add_test(corpus_test SOURCES corpus_test.cpp LIBS mrmp::envs mrmp::robots mrmp::experiments)
