"""The stores the ParaView tests compare."""

import sqlite3


def bricks_of(path):
    """Every brick row of a store, in key order: two stores are the same when these are equal."""
    with sqlite3.connect(path) as db:
        return db.execute("SELECT * FROM bricks ORDER BY representation, level, bx, by, bz").fetchall()
