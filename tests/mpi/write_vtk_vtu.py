"""Writes a .vtu again with VTK's own writer (vtkXMLUnstructuredGridWriter), its arrays in raw
appended data without compression, the layout brink's ranks read by point ranges:
write_vtk_vtu.py IN.vtu OUT.vtu UInt32|UInt64."""
import sys

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter

source, target, header = sys.argv[1:4]
reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(source)
reader.Update()
writer = vtkXMLUnstructuredGridWriter()
writer.SetFileName(target)
writer.SetInputData(reader.GetOutput())
writer.SetDataModeToAppended()
writer.EncodeAppendedDataOff()
writer.SetCompressorTypeToNone()
if header == "UInt32":
    writer.SetHeaderTypeToUInt32()
else:
    writer.SetHeaderTypeToUInt64()
if writer.Write() != 1:
    sys.exit(f"VTK could not write {target}")
