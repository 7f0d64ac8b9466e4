imutk_add_app(placement-compare SOURCES main.cpp DEPENDS imutk::stats imutk::report imutk::sim)
target_compile_definitions(placement-compare PRIVATE IMUTK_VERSION="${PROJECT_VERSION}"
                                                   IMUTK_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
