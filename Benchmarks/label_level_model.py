"""How far can a coarse level of a label volume get, with one plane and two labels a cell?

A model of the rendering benchmark's label measure (render_benchmark.py) in numpy, to try fits
that the converter does not make. Each cell of level L (blocks of 2^L voxels) is drawn at the
input's resolution as two labels on either side of a plane; orthographic rays along the
benchmark's four views take the first non-background voxel; the label disagreement is the
share of pixels, hit in either image, whose labels differ. The fits:

  nearest     the mode pyramid, ties to non-background (the benchmark's better baseline here);
  best plane  per cell, the pair of labels (among its five most frequent) and the plane (124
              lattice directions, every offset) that get the fewest of its voxels wrong;
  visible     the same, voxels weighted by how many of 26 directions see them from outside;
  fit to N views  best plane, then each cell refitted to what rays of N other views hit in it
              (the label the input shows there), twice;
  fit to the measured views  the same with the four measured views themselves: no fit the
              search reaches does better on them.

Run it with the build's environment:
    . build/env.sh && /usr/bin/python3 Benchmarks/label_level_model.py [--level 4] [volume]
(default volume: ../shared/data/ct_labels_totalseg_abdomen/labels.nii.gz). It prints a table.
"""

import argparse
import itertools
import math
import os
import time

import numpy as np
import vtk
from vtkmodules.util import numpy_support

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.environ.get("SVX_DATA_DIR", os.path.join(HERE, "..", "..", "shared", "data"))
MEASURED_VIEWS = [(30, 20), (120, -15), (210, 20), (300, 10)]  # render_benchmark's (azimuth, elevation)
OTHER_VIEWS = [(az, el) for az in range(0, 360, 45) for el in (-40, 5, 45)]
DIRECTIONS = [d for d in itertools.product(range(-2, 3), repeat=3) if d != (0, 0, 0)]


def read_labels(path):
    reader = vtk.vtkNIFTIImageReader() if path.endswith((".nii", ".nii.gz")) else vtk.vtkMetaImageReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    nx, ny, nz = image.GetDimensions()
    return numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx).astype(np.int32)


class View:
    """Orthographic rays along one view: for each pixel, the voxels (flat indices, -1 outside)
    that its ray passes, front to back, one sample per voxel spacing."""

    def __init__(self, shape, azimuth, elevation):
        a, e = math.radians(azimuth), math.radians(elevation)
        ray = np.array([-math.sin(a) * math.cos(e), -math.sin(e), -math.cos(a) * math.cos(e)])  # x, y, z
        right = np.cross(ray, [0.0, 1.0, 0.0])
        right /= np.linalg.norm(right)
        up = np.cross(right, ray)
        centre = (np.array(shape[::-1]) - 1) / 2.0
        half = int(math.ceil(np.linalg.norm(shape) / 2.0))
        side = np.arange(-half, half + 1, dtype=np.float32)
        self.samples = np.empty((len(side) ** 2, len(side)), np.int32)  # [pixel, depth]
        extent = np.array(shape[::-1])
        for i, u in enumerate(side):  # one column of pixels at a time
            v, t = np.meshgrid(side, side, indexing="ij")
            p = centre + u * right + v[..., None] * up + t[..., None] * ray  # [v, t, xyz]
            q = np.rint(p).astype(np.int64)
            inside = np.all((q >= 0) & (q < extent), axis=-1)
            flat = (q[..., 2] * shape[1] + q[..., 1]) * shape[2] + q[..., 0]
            self.samples[i * len(side):(i + 1) * len(side)] = np.where(inside, flat, -1)

    def first_hits(self, volume):
        """Per pixel: the first non-background label (-1: none) and the voxel it lies in."""
        values = np.where(self.samples >= 0, volume.ravel()[np.maximum(self.samples, 0)], 0)
        hit = values != 0
        depth = np.argmax(hit, axis=1)
        rows = np.arange(len(depth))
        any_hit = hit[rows, depth]
        return np.where(any_hit, values[rows, depth], -1), np.where(any_hit, self.samples[rows, depth], -1)


def disagreement(hits, reference):
    either = (hits >= 0) | (reference >= 0)
    return float((either & (hits != reference)).sum()) / max(int(either.sum()), 1)


class Model:
    def __init__(self, labels, level):
        self.labels = labels
        self.edge = 1 << level
        self.measured = [View(labels.shape, *v) for v in MEASURED_VIEWS]
        self.references = [view.first_hits(labels)[0] for view in self.measured]

    def measure(self, fitted):
        return sum(disagreement(v.first_hits(fitted)[0], r) for v, r in zip(self.measured, self.references)) / len(
            self.measured)

    def cells(self):
        e = self.edge
        for z, y, x in itertools.product(*(range(0, n, e) for n in self.labels.shape)):
            yield (slice(z, z + e), slice(y, y + e), slice(x, x + e))

    def nearest(self):
        out = np.empty_like(self.labels)
        for cell in self.cells():
            values, counts = np.unique(self.labels[cell], return_counts=True)
            tied = values[counts == counts.max()]
            out[cell] = tied[tied != 0][0] if (tied != 0).any() else tied[0]
        return out

    def best_planes(self, weights=None, wanted=None, weight_of_wanted=4.0):
        """Per cell, the two labels and plane with the least weighted error over its voxels and,
        where given, the labels wanted at voxels (flat index -> label) by rays of other views."""
        out = np.empty_like(self.labels)
        e = self.edge
        if wanted is not None:
            wz, wy, wx = np.unravel_index(wanted[0], self.labels.shape)
            cell_of = ((wz // e) * 4096 + wy // e) * 4096 + wx // e
            order = np.argsort(cell_of, kind="stable")
            cell_of, wz, wy, wx, wl = cell_of[order], wz[order], wy[order], wx[order], wanted[1][order]
        for cell in self.cells():
            block = self.labels[cell]
            w = np.ones(block.shape) if weights is None else weights[cell]
            zz, yy, xx = np.indices(block.shape)
            points = [(zz.ravel(), yy.ravel(), xx.ravel(), block.ravel(), w.ravel())]
            if wanted is not None:
                z0, y0, x0 = (c.start for c in cell)
                key = ((z0 // e) * 4096 + y0 // e) * 4096 + x0 // e
                lo, hi = np.searchsorted(cell_of, [key, key + 1])
                points.append((wz[lo:hi] - z0, wy[lo:hi] - y0, wx[lo:hi] - x0, wl[lo:hi],
                               np.full(hi - lo, weight_of_wanted)))
            pz, py, px, pl, pw = (np.concatenate(c) for c in zip(*points))
            candidates = np.unique(pl)
            if len(candidates) == 1:
                out[cell] = candidates[0]
                continue
            score = np.array([pw[pl == c].sum() for c in candidates])
            top = candidates[np.argsort(-score, kind="stable")[:5]]
            member = np.stack([pw * (pl == c) for c in top])
            best, best_key = -1.0, None
            for d in DIRECTIONS:
                s = d[0] * px + d[1] * py + d[2] * pz
                s0 = s.min()
                sums = np.stack([np.bincount(s - s0, weights=m) for m in member])
                below = np.concatenate([np.zeros((len(top), 1)), np.cumsum(sums, axis=1)], axis=1)
                # back label b below the offset, front label f from it on
                gain = below[:, None, :] - below[None, :, :] + below[None, :, -1:]
                b, f, i = np.unravel_index(np.argmax(gain), gain.shape)
                if gain[b, f, i] > best:
                    best, best_key = gain[b, f, i], (d, s0 + i, top[b], top[f])
            d, offset, back, front = best_key
            s = d[0] * xx + d[1] * yy + d[2] * zz
            out[cell] = np.where(s >= offset, front, back)
        return out

    def wanted_by(self, views, fitted):
        """What rays of `views` hit in `fitted`: at each fitted first hit, the input's label there
        (background where the input shows none); where only the input shows one, its label."""
        at, want = [], []
        for view in views:
            reference, reference_voxel = view.first_hits(self.labels)
            _, voxel = view.first_hits(fitted)
            drawn = voxel >= 0
            at += [voxel[drawn], reference_voxel[~drawn & (reference >= 0)]]
            want += [np.maximum(reference[drawn], 0), reference[~drawn & (reference >= 0)]]
        return np.concatenate(at), np.concatenate(want)

    def fit_to(self, views):
        fitted = self.best_planes()
        for _ in range(2):
            fitted = self.best_planes(wanted=self.wanted_by(views, fitted))
        return fitted


def seen_from_outside(labels):
    """For each voxel, of the 26 lattice directions how many reach it from outside the volume
    through background only."""
    solid = labels != 0
    count = np.zeros(labels.shape)
    for d in itertools.product((-1, 0, 1), repeat=3):
        if d == (0, 0, 0):
            continue
        # blocked[p]: some non-background voxel lies at p - k d, k >= 1
        blocked = np.zeros_like(solid)
        axis = next(i for i in range(3) if d[i])
        steps = range(1, solid.shape[axis]) if d[axis] > 0 else range(solid.shape[axis] - 2, -1, -1)
        for i in steps:
            before = [slice(None)] * 3
            before[axis] = i - d[axis]
            here = [slice(None)] * 3
            here[axis] = i
            layer = solid[tuple(before)] | blocked[tuple(before)]
            for k, j in enumerate(j for j in range(3) if j != axis):
                if d[j]:
                    layer = np.roll(layer, d[j], axis=k)
                    edge = [slice(None)] * 2
                    edge[k] = 0 if d[j] > 0 else -1
                    layer[tuple(edge)] = False
            blocked[tuple(here)] = layer
        count += ~blocked
    return count


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("volume", nargs="?", default=os.path.join(DATA, "ct_labels_totalseg_abdomen", "labels.nii.gz"))
    parser.add_argument("--level", type=int, default=4)
    args = parser.parse_args()
    labels = read_labels(args.volume)
    # Every view holds a sample per voxel of the cube around the volume's diagonal (int32).
    view_bytes = (2 * int(math.ceil(np.linalg.norm(labels.shape) / 2.0)) + 1) ** 3 * 4
    needed = view_bytes * (len(MEASURED_VIEWS) + len(OTHER_VIEWS))
    if needed > 4 << 30:
        parser.error("%s is %s voxels: its views would take %.0f GiB; the model is for volumes of a few "
                     "million voxels (the label volumes of ../shared/data)" % (args.volume, labels.shape[::-1],
                                                                               needed / float(1 << 30)))
    model = Model(labels, args.level)
    print("%s, %s voxels (z, y, x), %d labels, level %d: cells of %d^3" % (
        os.path.basename(os.path.dirname(args.volume)), labels.shape, len(np.unique(labels)), args.level, model.edge))
    start = time.perf_counter()
    baseline = model.measure(model.nearest())
    print("| fit | label disagreement | against nearest |\n|---|---|---|")
    print("| nearest | %.3f | 1.00 |" % baseline, flush=True)
    fits = [("best plane", lambda: model.best_planes()),
            ("visible (weights: directions + 0.5)", lambda: model.best_planes(weights=seen_from_outside(labels) + 0.5)),
            ("fit to %d other views" % len(OTHER_VIEWS),
             lambda: model.fit_to([View(labels.shape, *v) for v in OTHER_VIEWS])),
            ("fit to the measured views", lambda: model.fit_to(model.measured))]
    for name, fit in fits:
        d = model.measure(fit())
        print("| %s | %.3f | %.2f |" % (name, d, d / baseline), flush=True)
    print("(%.0f s)" % (time.perf_counter() - start))


if __name__ == "__main__":
    main()
