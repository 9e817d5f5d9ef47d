texgraph_node_family(util SOURCES
  node_const_number.cpp
  node_math_add.cpp
  node_util_sleep.cpp
  node_util_fail.cpp
  node_util_image.cpp
  node_util_read_number.cpp
  node_util_write_number.cpp
  node_util_gradient.cpp
  LIBS fmt::fmt
)
