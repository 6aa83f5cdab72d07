"""The 3D episode viewer: a viser server beside the API that replays evaluation and live
episodes (docs/viewer.md).

Importing this package is cheap (the API imports :mod:`backend.viewer.config` for its
links); viser and MuJoCo are loaded by the modules that need them.
"""
