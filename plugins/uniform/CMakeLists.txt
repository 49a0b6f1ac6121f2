undertow_add_plugin(uniform plugin.cpp)
