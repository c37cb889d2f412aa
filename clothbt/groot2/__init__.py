"""Groot2 attaches to a running clothbt tree as it does to BehaviorTree.CPP's.

    from clothbt.groot2 import Groot2Publisher

    with Groot2Publisher(tree, port=1667):     # REP on 1667, PUB on 1668, 127.0.0.1
        tree.tick_while_running()

Importing this package imports pyzmq and msgpack; `clothbt.bt` does not import it.
"""

from ._publisher import DEFAULT_PORT, Groot2Publisher, PublisherError

__all__ = ["DEFAULT_PORT", "Groot2Publisher", "PublisherError"]
