"""The finite-element twin of a DEA model (optional extra ``[fe]``: scikit-fem).

layer -> elastic -> contact: the articular surface extruded into a layer of quadratic
tetrahedra (``layer``), its stiffness with the back face bonded (``elastic``), and its
frictionless contact with the rigid head (``contact``). ``dea_engine.hip.cross_check``
builds it from a hip request and compares it with the DEA.
"""
