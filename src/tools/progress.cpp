namespace ibmfem {}
