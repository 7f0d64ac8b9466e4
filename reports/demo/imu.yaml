# IMU noise model (Kalibr format), fitted by imutk from Allan deviation (IEEE Std 952 model); largest value over each sensor's axes, not inflated
accelerometer_noise_density: 0.00392135  # [m/s^2/sqrt(Hz)]
gyroscope_noise_density: 8.73432e-05  # [rad/s/sqrt(Hz)]
rostopic: /imu0
update_rate: 199.99999999989768  # [Hz]
# note: gx: no rate random walk term K in the fit
# note: gy: no rate random walk term K in the fit
# note: gz: no rate random walk term K in the fit
# note: ax: no rate random walk term K in the fit
# note: ay: no rate random walk term K in the fit
# note: az: no rate random walk term K in the fit
