"""ROS interop without a ROS install, on the pure-Python ``rosbags`` library.

- :func:`~fleetsim.ros.export.export_bag`: a ``fleetsim run`` / ``fleetsim record``
  directory as a ROS 1 bag or a ROS 2 bag (sqlite3 or mcap): LaserScan per scanner,
  odometry, the EKF pose, ground truth and tf after REP 105.
- :func:`~fleetsim.ros.detect.detect_bag`: LaserScan (+ pose) topics of any bag, fused into
  the 360° scan and run through the online detector; hypotheses as JSON and as a bag.
- Maps travel through :mod:`fleetsim.worlds.ros_map` (import) and :mod:`fleetsim.worlds.raster` (export).

``rosbags`` is the optional extra ``ros`` (``pip install fleetsim[ros]``); it is imported
only when a bag is opened (:func:`~fleetsim.ros.msgs.require_rosbags`).
"""
