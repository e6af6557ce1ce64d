"""The interface layer of Srivastava et al. (2014): pose references, TryRefine and the outer loop."""
