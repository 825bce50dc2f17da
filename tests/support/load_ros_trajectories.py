#!/usr/bin/python3
"""Loads each trajectory file given into Debian's ROS message classes (python3-trajectory-msgs, the
ROS 1 genpy messages): fills a trajectory_msgs/JointTrajectory from the file's dictionary as
genpy's fill_message_args does (an unknown field, a wrong list or a wrong time fails), serializes it
and reads it back. A ROS 2 file ({sec, nanosec} times) is loaded with its two time fields renamed to
ROS 1's {secs, nsecs}, the one difference between the two messages. Prints one line a file.
Exit 77 when the message classes are not installed, 1 when a file does not load."""
import io
import json
import sys

try:
    import genpy.message
    from trajectory_msgs.msg import JointTrajectory
except ImportError as missing:
    print(f"ROS message classes missing ({missing}): apt-get install python3-trajectory-msgs")
    sys.exit(77)


def as_ros1(value):
    if isinstance(value, dict):
        renamed = {{"sec": "secs", "nanosec": "nsecs"}.get(key, key): as_ros1(item) for key, item in value.items()}
        return renamed
    if isinstance(value, list):
        return [as_ros1(item) for item in value]
    return value


failed = False
for path in sys.argv[1:]:
    with open(path, encoding="utf-8") as file:
        document = json.load(file)
    ros2 = "sec" in document.get("header", {}).get("stamp", {})
    try:
        message = JointTrajectory()
        genpy.message.fill_message_args(message, [as_ros1(document) if ros2 else document])
        buffer = io.BytesIO()
        message.serialize(buffer)
        back = JointTrajectory()
        back.deserialize(buffer.getvalue())
        last = back.points[-1].time_from_start
        print(f"{path}: ROS {2 if ros2 else 1}, {len(back.joint_names)} joints, {len(back.points)} points, "
              f"last at {last.secs}.{last.nsecs:09d} s, frame {back.header.frame_id}")
    except Exception as error:  # genpy raises several kinds; each one is a file that does not load
        print(f"{path}: does not load: {type(error).__name__}: {error}")
        failed = True
sys.exit(1 if failed else 0)
