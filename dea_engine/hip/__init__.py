"""The ``"hip_contact"`` analysis (seed section 4.2): a patient's acetabulum, from a
radiograph, a spherical cap or a CT/MRI mesh, loaded by explicit forces or by a
measured activity, solved on the rigid-body-spring engine."""
