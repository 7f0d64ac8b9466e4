imutk_add_module(synth SOURCES generator.cpp flicker.cpp channel_spec.cpp DEPENDS imutk::core imutk::io
                 PRIVATE_DEPENDS)
