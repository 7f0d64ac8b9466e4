imutk_add_module(synth SOURCES generator.cpp flicker.cpp channel_spec.cpp DEPENDS imutk::core
                 PRIVATE_DEPENDS)
