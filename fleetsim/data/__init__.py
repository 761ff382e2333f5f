"""Data out of the simulator: the main run's logs, recorded datasets (the thesis protocol),
endless generated streams, detector evaluation on fresh episodes and the training wiring."""
