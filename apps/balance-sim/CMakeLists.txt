imutk_add_app(balance-sim SOURCES main.cpp DEPENDS imutk::sim imutk::noise imutk::stats imutk::kalman imutk::figure)
