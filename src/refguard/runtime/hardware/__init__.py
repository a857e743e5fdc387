"""Hardware adapters behind extras, with the same interfaces as the simulator.

- :mod:`refguard.runtime.hardware.xarm`: a UF850 executor on ``xarm-python-sdk``
  (extra ``xarm``);
- :mod:`refguard.runtime.hardware.realsense`: RGB-D frames from ``pyrealsense2``
  (extra ``realsense``) with intrinsics from the device and extrinsics from a
  calibration file;
- :mod:`refguard.runtime.hardware.env`: :class:`HardwareEnv`, the runtime
  :class:`~refguard.runtime.env.Env` over both.

None of this has been run on a robot or a camera here: the adapters are tested against
fakes that record the SDK calls (see ``docs/hardware.md``). Importing this package imports
no SDK; each adapter imports its SDK when it is constructed.
"""
