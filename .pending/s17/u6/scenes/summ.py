import csv, sys, math
f=sys.argv[1]
r=list(csv.DictReader(open(f)))
if not r: print('empty'); sys.exit()
cols=r[0].keys()
tips=[c for c in cols if c.endswith(('.tip_axial','.tip_inplane','.tip_outofplane'))]
nan=any(not math.isfinite(float(v)) for row in r for k,v in row.items() if k!='warnings' and v not in ('',None))
print(f, 'rows',len(r),'t_end',r[-1]['t'],'nan',nan)
e=[float(x['energy']) for x in r]; print(' energy first %.6g last %.6g min %.6g max %.6g'%(e[0],e[-1],min(e),max(e)))
for k in ['linear_momentum_x','linear_momentum_y','linear_momentum_z','angular_momentum_x','angular_momentum_y','angular_momentum_z']:
    v=[float(x[k]) for x in r]; print(' %s first %.6g last %.6g'%(k,v[0],v[-1]),end=';')
print()
for c in tips:
    v=[float(x[c]) for x in r]; print(' %s maxabs %.4g last %.4g'%(c,max(abs(a) for a in v),v[-1]))
for extra in sys.argv[2:]:
    v=[float(x[extra]) for x in r]; print(' %s first %.5g last %.5g min %.5g max %.5g'%(extra,v[0],v[-1],min(v),max(v)))
w=[(x['t'],x['warnings']) for x in r if x['warnings']]
print(' warnings rows',len(w), w[:2], w[-1:] )
