# IMU noise model (Kalibr format), fitted by imutk from Allan deviation (IEEE Std 952 model); largest value over each sensor's axes, not inflated
accelerometer_noise_density: 0.00392184  # [m/s^2/sqrt(Hz)]
accelerometer_random_walk: 7.51886e-05  # [m/s^3/sqrt(Hz)]
gyroscope_noise_density: 8.73432e-05  # [rad/s/sqrt(Hz)]
gyroscope_random_walk: 5.63261e-06  # [rad/s^2/sqrt(Hz)]
rostopic: /imu0
update_rate: 200  # [Hz]
# note: gy: rate random walk K not resolved by the data; written as its one-sided 95 % upper bound 0.000322725 deg/s/sqrt(s) (tightest at tau 327.68 s)
# note: gz: rate random walk K not resolved by the data; written as its one-sided 95 % upper bound 0.000212484 deg/s/sqrt(s) (tightest at tau 655.36 s)
# note: ax: rate random walk K not resolved by the data; written as its one-sided 95 % upper bound 4.91571e-05 m/s^2/sqrt(s) (tightest at tau 655.36 s)
# note: ay: rate random walk K not resolved by the data; written as its one-sided 95 % upper bound 7.51886e-05 m/s^2/sqrt(s) (tightest at tau 163.84 s)
# note: az: rate random walk K not resolved by the data; written as its one-sided 95 % upper bound 4.4125e-05 m/s^2/sqrt(s) (tightest at tau 655.36 s)
