"""The TAMP domains: each has a problem spec, an instance generator, a PDDL model and pose generators."""
