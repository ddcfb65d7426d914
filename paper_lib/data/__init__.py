"""The training data: BVH reading with forward kinematics (:mod:`.bvh`) and the checksummed
registry of CMU trials (:mod:`.trials`). Step 1 of the method: frames of 3D body points."""

from .bvh import Body, Motion, Skeleton, forward_kinematics, read_bvh
from .trials import Trial, fetch_trial, get_trial, kind_of, load_trial, motions_of, registry

__all__ = ["Body", "Motion", "Skeleton", "forward_kinematics", "read_bvh", "Trial", "fetch_trial", "get_trial",
           "kind_of", "load_trial", "motions_of", "registry"]
