imutk_add_test(sim_plant_test SOURCES plant_test.cpp DEPENDS imutk::sim)
imutk_add_test(sim_control_test SOURCES control_test.cpp DEPENDS imutk::sim)
imutk_add_test(sim_prediction_test SOURCES prediction_test.cpp DEPENDS imutk::sim)
imutk_add_test(sim_drive_response_test SOURCES drive_response_test.cpp DEPENDS imutk::sim)
