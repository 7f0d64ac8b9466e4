imutk_add_module(io
  SOURCES column_names.cpp text_source.cpp timing.cpp finish.cpp text_reader.cpp mat_reader.cpp reader.cpp writer.cpp scale_spec.cpp mat_contents.cpp
  DEPENDS imutk::core
  PRIVATE_DEPENDS imutk_fast_float PkgConfig::MATIO)
