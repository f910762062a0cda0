"""catsim from Python: drive runs, write controllers, train on the ring road.

    import catsim
    with catsim.Host("configs/paper_velocity_control.yaml", args={"r": 3.0}) as host:
        vel = host.subscribe("/ego/vel")
        host.step(100)
        print(host.time, vel.latest().linear.x)

catsim.Host is the kernel's embedding face (the run catsim-host makes, same bag for the same
scenario and seed); catsim.msg holds every message type; catsim.gym the ring-road env.
A Python controller is a class with step(self, ctx) run by the scenario entry `plugin: python`
(see sdk/examples/python/tutorial_law.py).
"""
from . import _catsim
from ._catsim import Error, Host, PluginContext, Publisher, Subscriber
from . import msg

__all__ = ["Error", "Host", "PluginContext", "Publisher", "Subscriber", "msg"]
