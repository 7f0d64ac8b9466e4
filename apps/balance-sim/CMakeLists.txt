imutk_add_app(balance-sim SOURCES main.cpp DEPENDS imutk::sim imutk::noise imutk::report imutk::kalman imutk::figure)
