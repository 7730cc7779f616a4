# Tests of plugins/common/plane_math: the plane and tilt geometry on closed forms.
mint_add_test(mint_plane_math_tests SOURCES plane_math_test.cpp LIBRARIES mint_plane_math)
