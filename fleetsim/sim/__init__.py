"""The simulator: the world (a pymunk space), its bodies and catalogue, the S300 scanners and
their ray casting, wheel odometry, field error sources and each robot's pose source."""
