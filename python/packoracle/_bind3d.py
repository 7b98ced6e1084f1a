"""3D functions (mesh_check, certify3d): see below."""
__all__ = []
