plugin_libraries: [[a]]
