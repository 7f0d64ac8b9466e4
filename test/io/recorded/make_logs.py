#!/usr/bin/python3
"""Writes the recorded-message test logs: one set of IMU samples as CSV (the reference), ROS 1 bags through the
rosbag package (none/bz2/lz4 chunks), ROS 2 sqlite3 bags with CDR per the ROS 2 serialisation rules (DDS-XTypes
plain CDR, little-endian, alignment from the end of the 4-byte encapsulation header), PX4 ULog per its published
format, the CDR messages for the MCAP writer (write_mcap.cjs), and gzip/zstd copies of the CSV.

Usage: make_logs.py OUT_DIR [--samples N] [--from-csv FILE]   (--from-csv: gyro columns of a real log)
Run with Debian's python3 (/usr/bin/python3): rosbag and sensor_msgs are Debian packages."""
import argparse
import gzip
import math
import os
import random
import sqlite3
import struct
import subprocess

RATE_HZ = 200.0
T0_NS = 1_700_000_000 * 10**9 + 123_456_789   # header stamp of the first sample
RECEIVE_STEP_NS = 5_001_000                    # the logger's clock runs 0.02 % slow: receive rate 199.96 Hz
NAMES = ["gyro_x", "gyro_y", "gyro_z", "accel_x", "accel_y", "accel_z"]


def samples(count, seed=11):
    rng = random.Random(seed)
    rows = []
    for i in range(count):
        gyro = [rng.gauss(0.0, 0.01) + 0.001 * k for k in range(3)]
        accel = [rng.gauss(0.0, 0.05), rng.gauss(0.0, 0.05), 9.81 + rng.gauss(0.0, 0.05)]
        rows.append(gyro + accel)
    return rows


def stamps(count, step_ns):
    return [T0_NS + i * step_ns for i in range(count)]


def write_csv(path, header_ns, rows, gz=False):
    lines = ["time [s]," + ",".join(n + (" [rad/s]" if n.startswith("gyro") else " [m/s^2]") for n in NAMES)]
    for t, row in zip(header_ns, rows):
        lines.append(repr((t - header_ns[0]) / 1e9) + "," + ",".join(repr(v) for v in row))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


# ---- ROS 2 CDR (sensor_msgs/msg/Imu) ----
def cdr_imu(stamp_ns, row, frame_id="imu_link"):
    out = bytearray(b"\x00\x01\x00\x00")  # CDR little-endian

    def align(n):
        while (len(out) - 4) % n:
            out.append(0)

    sec, nsec = divmod(stamp_ns, 10**9)
    align(4)
    out += struct.pack("<iI", sec, nsec)
    name = frame_id.encode() + b"\x00"
    out += struct.pack("<I", len(name)) + name
    align(8)
    orientation = [0.0, 0.0, 0.0, 1.0]
    covariance = [0.0] * 9
    values = orientation + covariance + row[0:3] + covariance + row[3:6] + covariance
    out += struct.pack("<37d", *values)
    return bytes(out)


def cdr_string(text):
    out = bytearray(b"\x00\x01\x00\x00")
    data = text.encode() + b"\x00"
    out += struct.pack("<I", len(data)) + data
    return bytes(out)


def write_db3(path, topics):
    """topics: list of (name, type, [(receive_ns, cdr bytes)])."""
    if os.path.exists(path):
        os.remove(path)
    db = sqlite3.connect(path)
    db.execute("CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL)")
    db.execute("INSERT INTO schema VALUES (3, 'humble')")
    db.execute("CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
               "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL)")
    db.execute("CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, "
               "timestamp INTEGER NOT NULL, data BLOB NOT NULL)")
    db.execute("CREATE INDEX timestamp_idx ON messages (timestamp ASC)")
    for index, (name, type_, messages) in enumerate(topics, start=1):
        db.execute("INSERT INTO topics VALUES (?, ?, ?, 'cdr', '')", (index, name, type_))
        db.executemany("INSERT INTO messages(topic_id, timestamp, data) VALUES (?, ?, ?)",
                       [(index, t, data) for t, data in messages])
    db.commit()
    db.close()


def write_bag_folder(folder, topics, count):
    os.makedirs(folder, exist_ok=True)
    write_db3(os.path.join(folder, "imu_bag_0.db3"), topics)
    with open(os.path.join(folder, "metadata.yaml"), "w") as f:
        f.write("rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"
                "  duration:\n    nanoseconds: %d\n  message_count: %d\n"
                "  relative_file_paths:\n    - imu_bag_0.db3\n" % (count * 5_000_000, count))


def metadata_yaml(storage, files, topics):
    """rosbag2's metadata.yaml (version 5) for a bag of these files; files: [(name, [(topic, messages)])]."""
    def time_range(messages):
        times = [t for t, _ in messages]
        return (min(times), max(times) - min(times)) if times else (0, 0)

    everything = [m for _, parts in files for _, messages in parts for m in messages]
    start, duration = time_range(everything)
    counts = {name: 0 for name, _ in topics}
    for _, parts in files:
        for name, messages in parts:
            counts[name] += len(messages)
    lines = ["rosbag2_bagfile_information:", "  version: 5", "  storage_identifier: %s" % storage,
             "  duration:", "    nanoseconds: %d" % duration, "  starting_time:",
             "    nanoseconds_since_epoch: %d" % start, "  message_count: %d" % len(everything),
             "  topics_with_message_count:"]
    for name, type_ in topics:
        lines += ["    - topic_metadata:", "        name: %s" % name, "        type: %s" % type_,
                  "        serialization_format: cdr", "        offered_qos_profiles: \"\"",
                  "      message_count: %d" % counts[name]]
    lines += ["  compression_format: \"\"", "  compression_mode: \"\"", "  relative_file_paths:"]
    lines += ["    - %s" % name for name, _ in files]
    lines += ["  files:"]
    for name, parts in files:
        file_start, file_duration = time_range([m for _, messages in parts for m in messages])
        lines += ["    - path: %s" % name, "      starting_time:", "        nanoseconds_since_epoch: %d" % file_start,
                  "      duration:", "        nanoseconds: %d" % file_duration,
                  "      message_count: %d" % sum(len(messages) for _, messages in parts)]
    return "\n".join(lines) + "\n"


def write_split_bags(out, topics, pieces=3):
    """One recording split into several files, as ros2 bag record --max-bag-size does, in both storages: the
    IMU messages in consecutive pieces, the other topic in the first file only, and from the second file on the
    topics listed in another order (so their ids differ from file to file)."""
    (imu_name, imu_type, imu), (other_name, other_type, other) = topics
    bounds = [len(imu) * k // pieces for k in range(pieces + 1)]
    parts = []
    for k in range(pieces):
        part = [(imu_name, imu[bounds[k]:bounds[k + 1]]), (other_name, other if k == 0 else [])]
        parts.append(part if k == 0 else part[::-1])
    types = {imu_name: imu_type, other_name: other_type}
    for storage, folder in [("sqlite3", "imu_split_db3"), ("mcap", "imu_split_mcap")]:
        os.makedirs(os.path.join(out, folder), exist_ok=True)
        names = []
        for k, part in enumerate(parts):
            listed = [(name, types[name], messages) for name, messages in part]
            if storage == "sqlite3":
                names.append("imu_split_%d.db3" % k)
                write_db3(os.path.join(out, folder, names[-1]), listed)
            else:
                names.append("imu_split_%d_zstd.mcap" % k)  # written by write_mcap.cjs from this input
                write_mcap_input(os.path.join(out, folder, "imu_split_%d_mcap_input.bin" % k), listed)
        with open(os.path.join(out, folder, "metadata.yaml"), "w") as f:
            f.write(metadata_yaml(storage, list(zip(names, parts)), [(imu_name, imu_type), (other_name, other_type)]))


def write_mcap_input(path, topics):
    """For write_mcap.cjs: u8 topic count, then per topic (u16 len, name, u16 len, type), then per message
    u8 topic index, u64 log time, u32 length, CDR bytes."""
    with open(path, "wb") as f:
        f.write(struct.pack("<B", len(topics)))
        for name, type_, _ in topics:
            f.write(struct.pack("<H", len(name)) + name.encode() + struct.pack("<H", len(type_)) + type_.encode())
        merged = sorted((t, index, data) for index, (_, _, messages) in enumerate(topics) for t, data in messages)
        for t, index, data in merged:
            f.write(struct.pack("<BQI", index, t, len(data)) + data)


# ---- ROS 1 (rosbag) ----
def write_ros1(path, compression, topics_rows, other=True):
    import genpy
    import rosbag
    from sensor_msgs.msg import Imu
    from std_msgs.msg import String

    with rosbag.Bag(path, "w", compression=compression) as bag:
        for topic, header_ns, receive_ns, rows in topics_rows:
            for h, r, row in zip(header_ns, receive_ns, rows):
                m = Imu()
                m.header.stamp = genpy.Time(nsecs=h)
                m.header.frame_id = "imu_link"
                m.orientation.w = 1.0
                m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z = row[0:3]
                m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z = row[3:6]
                bag.write(topic, m, genpy.Time(nsecs=r))
        if other:
            bag.write("/rosout_text", String(data="hello"), genpy.Time(nsecs=T0_NS))


# ---- PX4 ULog ----
SENSOR_COMBINED = ("sensor_combined:uint64_t timestamp;float[3] gyro_rad;uint32_t gyro_integral_dt;"
                   "int32_t accelerometer_timestamp_relative;float[3] accelerometer_m_s2;"
                   "uint32_t accelerometer_integral_dt;uint8_t accelerometer_clipping;uint8_t gyro_clipping;"
                   "uint8_t accel_calibration_count;uint8_t gyro_calibration_count;")
SENSOR_GYRO = ("sensor_gyro:uint64_t timestamp;uint64_t timestamp_sample;uint32_t device_id;float x;float y;"
               "float z;float temperature;uint32_t error_count;uint8_t[3] clip_counter;uint8_t samples;"
               "uint8_t[4] _padding0;")


def ulog_message(kind, payload):
    return struct.pack("<HB", len(payload), ord(kind)) + payload


def write_ulog(path, rows, header_us, gyro_instances=0, truncate_last=False):
    out = bytearray(b"ULog\x01\x12\x35" + struct.pack("<BQ", 1, header_us[0]))
    out += ulog_message("B", bytes(8) + bytes(8) + bytes(24))
    out += ulog_message("F", SENSOR_COMBINED.encode())
    out += ulog_message("F", SENSOR_GYRO.encode())
    info = b"char[5] sys_name"
    out += ulog_message("I", struct.pack("<B", len(info)) + info + b"PX4\x00\x00")
    out += ulog_message("A", struct.pack("<BH", 0, 0) + b"sensor_combined")
    for instance in range(gyro_instances):
        out += ulog_message("A", struct.pack("<BH", instance, 1 + instance) + b"sensor_gyro")
    for t, row in zip(header_us, rows):
        # The logger stamps sensor_combined when it publishes; the gyro sample is 200 us older.
        out += ulog_message("D", struct.pack("<H", 0) + struct.pack("<Q3fIi3fIBBBB", t, *row[0:3], 5000, 0,
                                                                         *row[3:6], 5000, 0, 0, 1, 1))
        for instance in range(gyro_instances):
            out += ulog_message("D", struct.pack("<H", 1 + instance) +
                                struct.pack("<QQI3ffI3BB4x", t + 300, t, 1234 + instance, *row[0:3], 40.0, 0, 0, 0,
                                            0, 1))
    out += ulog_message("L", struct.pack("<BQ", ord("6"), header_us[-1]) + b"done")
    with open(path, "wb") as f:
        f.write(out)


def float32(rows):
    return [[struct.unpack("<f", struct.pack("<f", v))[0] for v in row] for row in rows]


def dropped(count):
    """Issue 21's PX4 case: the samples kept when 8 dropouts (3 to 10 samples) follow samples 200k - 1, k = 1..8."""
    return [i for i in range(count) if not any(200 * k <= i < 200 * k + 2 + k for k in range(1, 9))]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("--samples", type=int, default=2000)
    parser.add_argument("--from-csv", help="use the gyro columns of this CSV (time,gx[,gy,gz]) as the data")
    parser.add_argument("--max-rows", type=int, default=0, help="with --from-csv: at most this many rows")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    out = lambda name: os.path.join(args.out, name)

    if args.from_csv:
        rows = []
        with open(args.from_csv) as f:
            next(f)
            for line in f:
                if args.max_rows and len(rows) == args.max_rows:
                    break
                fields = [float(x) for x in line.split(",")[1:]]
                rows.append((fields + [0.0, 0.0, 0.0, 0.0, 0.0, 0.0])[:3] + [0.0, 0.0, 9.81])
        step_ns = 10_000_000
    else:
        rows = samples(args.samples)
        step_ns = 5_000_000
    count = len(rows)
    header_ns = stamps(count, step_ns)
    receive_ns = [T0_NS + 2_000_000 + i * (step_ns + step_ns // 5000) for i in range(count)]
    write_csv(out("imu.csv"), header_ns, rows)
    with open(out("imu.csv"), "rb") as f:
        text = f.read()
    with gzip.open(out("imu.csv.gz"), "wb") as f:
        f.write(text)
    subprocess.run(["zstd", "-q", "-f", out("imu.csv"), "-o", out("imu.csv.zst")], check=True)

    imu = [(r, cdr_imu(h, row)) for h, r, row in zip(header_ns, receive_ns, rows)]
    other = [(receive_ns[0], cdr_string("hello"))]
    topics = [("/imu", "sensor_msgs/msg/Imu", imu), ("/rosout_text", "std_msgs/msg/String", other)]
    write_db3(out("imu.db3"), topics)
    write_bag_folder(out("imu_bag"), topics, count)
    write_mcap_input(out("imu_mcap_input.bin"), topics)
    write_split_bags(args.out, topics)
    if args.from_csv:
        pass
    else:
        second = [(r, cdr_imu(h, row)) for h, r, row in zip(header_ns[:100], receive_ns[:100], rows[:100])]
        two = topics + [("/imu2", "sensor_msgs/msg/Imu", second), ("/empty_imu", "sensor_msgs/msg/Imu", [])]
        write_db3(out("imu_two.db3"), two)
        write_mcap_input(out("imu_two_mcap_input.bin"), two)
        zero = [(r, cdr_imu(0, row)) for r, row in zip(receive_ns, rows)]
        write_db3(out("imu_zero_stamps.db3"), [("/imu", "sensor_msgs/msg/Imu", zero)])
        # The ULog's dropouts (below) in every recorded format: analysed across them the same way.
        kept = dropped(count)
        gaps = [("/imu", "sensor_msgs/msg/Imu", [imu[i] for i in kept])]
        write_db3(out("imu_gaps.db3"), gaps)
        write_mcap_input(out("imu_gaps_mcap_input.bin"), gaps)
        write_ros1(out("imu_gaps.bag"), "lz4", [("/imu", [header_ns[i] for i in kept], [receive_ns[i] for i in kept],
                                                  [rows[i] for i in kept])])
        # Longer than one range of the sqlite3 reader's tasks (65536 rowids): 140 000 messages after the text
        # topic's one, as the bag and as CSV, and the same bag with message 100 001 cut short.
        long_rows = samples(140_000, seed=12)
        long_ns = stamps(len(long_rows), step_ns)
        write_csv(out("imu_long.csv"), long_ns, long_rows)
        long_imu = [(t, cdr_imu(t, row)) for t, row in zip(long_ns, long_rows)]
        write_db3(out("imu_long.db3"), [("/rosout_text", "std_msgs/msg/String", other),
                                        ("/imu", "sensor_msgs/msg/Imu", long_imu)])
        long_imu[100_000] = (long_imu[100_000][0], long_imu[100_000][1][:40])
        write_db3(out("imu_long_bad.db3"), [("/rosout_text", "std_msgs/msg/String", other),
                                            ("/imu", "sensor_msgs/msg/Imu", long_imu)])

    for compression in ["none", "bz2", "lz4"]:
        write_ros1(out("imu_%s.bag" % compression), compression, [("/imu", header_ns, receive_ns, rows)])
    if not args.from_csv:
        write_ros1(out("imu_two.bag"), "lz4", [("/imu", header_ns, receive_ns, rows),
                                                ("/imu2", header_ns[:50], receive_ns[:50], rows[:50])])
        # ULog: float32 values, microsecond times; its own reference CSV.
        rows32 = float32(rows)
        header_us = [(t - T0_NS) // 1000 + 10_000_000 for t in header_ns]
        write_ulog(out("imu.ulg"), rows32, header_us)
        write_ulog(out("imu_gyros.ulg"), rows32, header_us, gyro_instances=2)
        # Issue 21's PX4 case: sensor_combined with 8 dropouts.
        kept = dropped(count)
        write_ulog(out("imu_gaps.ulg"), [rows32[i] for i in kept], [header_us[i] for i in kept])
        write_csv(out("imu_ulog.csv"), [t * 1000 for t in header_us], rows32)


if __name__ == "__main__":
    main()
