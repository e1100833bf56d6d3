"""xwd_to_png.py SCREEN.xwd OUT.png: an Xvfb screen (its -fbdir file, XWD ZPixmap of 24 or 32
bits a pixel) as a PNG."""

import struct
import sys

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter

data = open(sys.argv[1], "rb").read()
header = struct.unpack(">25I", data[:100])
header_size, width, height, byte_order = header[0], header[4], header[5], header[7]
bits_per_pixel, bytes_per_line, colours = header[11], header[12], header[19]
start = header_size + colours * 12
pixels = np.frombuffer(data[start:start + bytes_per_line * height], np.uint8).reshape(height, bytes_per_line)
pixels = pixels[:, :width * bits_per_pixel // 8].reshape(height, width, bits_per_pixel // 8)
rgb = pixels[:, :, [2, 1, 0]] if byte_order == 0 else pixels[:, :, [1, 2, 3]]
rgb = np.ascontiguousarray(rgb[::-1])  # VTK's images start at the bottom row
image = vtkImageData()
image.SetDimensions(width, height, 1)
image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(rgb.reshape(-1, 3)))
writer = vtkPNGWriter()
writer.SetFileName(sys.argv[2])
writer.SetInputData(image)
writer.Write()
