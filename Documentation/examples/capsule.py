# The surface of the thesis' figure 4.7 for Documentation/fields.md: a cylinder of radius 1 and
# length 3 closed by a hemisphere, as an irregular triangle mesh (jittered rings, Delaunay in
# the disc of arc length from the pole). Usage: python3 capsule.py OUT.ply
import numpy as np, vtk
rng=np.random.default_rng(3); r=1.0; L=3.0; arc=np.pi/2*r; total=arc+L; h=0.07
pts=[(0,0)]
nr=int(total/h)
for i in range(1,nr+1):
    s=i*total/nr
    circ=2*np.pi*(r*np.sin(min(s/r,np.pi/2)))
    m=max(6,int(circ/h))
    th=np.arange(m)*2*np.pi/m + rng.uniform(-.3,.3,m)*2*np.pi/m + (i%2)*np.pi/m
    ss=s+ (rng.uniform(-.25,.25,m)*total/nr if i<nr else 0)
    for a,b in zip(np.broadcast_to(ss,(m,)),th): pts.append((a*np.cos(b),a*np.sin(b)))
pts=np.array(pts)
p=vtk.vtkPoints(); 
for x,y in pts: p.InsertNextPoint(x,y,0)
pd=vtk.vtkPolyData(); pd.SetPoints(p)
d=vtk.vtkDelaunay2D(); d.SetInputData(pd); d.Update(); out=d.GetOutput()
P=out.GetPoints()
for i in range(out.GetNumberOfPoints()):
    x,y,_=P.GetPoint(i); s=np.hypot(x,y); th=np.arctan2(y,x)
    if s<=arc: phi=s/r; q=(r*np.sin(phi)*np.cos(th), r*np.sin(phi)*np.sin(th), r*np.cos(phi))
    else: q=(r*np.cos(th), r*np.sin(th), arc-s)
    P.SetPoint(i,q)
w=vtk.vtkPLYWriter(); import sys; w.SetFileName(sys.argv[1]); w.SetInputData(out); w.Write()
print(out.GetNumberOfPoints(), out.GetNumberOfPolys())
