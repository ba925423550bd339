"""ggemtools: post-processing and reference solutions for ggemCapsuleFoam.

Plain numpy; no OpenFOAM python bindings are needed.
"""
