"""The benchmark studies, one module and one YAML configuration each (``fleetsim bench STUDY``),
and the parts several studies share: the detector-evaluation rows (:mod:`.evalrows`), the
models a study trains for itself (:mod:`.trained`), the noise sweep's columns and the IR-SIM
baseline of env-speed."""
