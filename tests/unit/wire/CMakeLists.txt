picket_add_test(NAME test_wire SOURCES test_wire.cpp LIBS picket_wire picket_test_support)
