imutk_add_app(allan-variance SOURCES main.cpp DEPENDS imutk::io imutk::allan imutk::noise imutk::figure)
