# one unit-test executable per source area; each subfolder mirrors a source folder
picket_add_parts(wire scenarios render world sensors server robot monitor)
