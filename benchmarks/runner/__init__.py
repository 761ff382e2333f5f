"""What every study runs on: its configuration, the sweep runner (process pool or Ray), the
suite driver behind ``fleetsim bench``, machine and load records, result files and pages."""
