"""TAMP approaches: the interface layer (Alg. 1 + Alg. 2) and the baselines it is compared with."""
