imutk_add_app(qr-tune SOURCES main.cpp options.cpp DEPENDS imutk::kalman imutk::noise imutk::stats imutk::io imutk::figure)
