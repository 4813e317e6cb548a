"""Frames in, balls out over time: image, folder, video, camera and bag inputs (``sources``), the
ball tracker (``tracker``) and the ROS 1 node (``ros``)."""
