# unit tests of picket_render against an independent 3D ray cast written in the test
picket_add_test(NAME test_render SOURCES renderer_test.cpp LIBS picket_render)
