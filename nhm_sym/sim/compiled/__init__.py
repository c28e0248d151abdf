"""The loops compiled to C: the on-disk cache of compiled functions (:mod:`.cache`), the
BDF2 integrator and its C (:mod:`.bdf2`, ``bdf2.c``), the continuous loop
(:mod:`.continuous`, backend ``continuous-compiled``) and the sampled loop as one CasADi
function (:mod:`.sampled_function`) with its runner (:mod:`.sampled`, backend
``sampled-compiled``)."""
