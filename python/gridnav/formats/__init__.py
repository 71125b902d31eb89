"""The file formats gridnav reads and writes, below every layer that uses them: CARMEN logs, ROS 1
and ROS 2 bags, ROS map_server maps, gridnav's own map.npz, OMPL benchmark logs (the MovingAI
reader is the core's, ``read_movingai_map``), and the atomic write every file goes through. They
know the schema (``config``) and the core, nothing of the sources, pipelines or commands above."""
