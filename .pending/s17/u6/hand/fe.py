# independent rotating-cantilever FE (Hermite cubics, 5-pt Gauss), section tables linear between stations
import numpy as np, scipy.linalg as sl, sys
def interp(st, v, x): return np.interp(x, st, v)
def freqs(L, r0, mtip, st, mass, ei, Om, plane, ne=200, nm=4):
    st=np.asarray(st)*L
    g, w = np.polynomial.legendre.leggauss(6)
    nd=2*(ne+1); K=np.zeros((nd,nd)); M=np.zeros((nd,nd)); G=np.zeros((nd,nd))
    # tension T(x) = int_x^L m (r0+xi) dxi Om^2 + mtip (r0+L) Om^2 ; compute by fine quadrature
    xf=np.linspace(0,L,20001); mf=interp(st,mass,xf); f=mf*(r0+xf)
    cum=np.concatenate([[0],np.cumsum((f[1:]+f[:-1])/2*np.diff(xf))])
    T=lambda x: (np.interp(x,xf,cum[-1]-cum) + mtip*(r0+L))
    h=L/ne
    for e in range(ne):
        x0=e*h
        for gi,wi in zip(g,w):
            xi=(gi+1)/2; x=x0+xi*h; ww=wi*h/2
            N=np.array([1-3*xi**2+2*xi**3, h*(xi-2*xi**2+xi**3), 3*xi**2-2*xi**3, h*(-xi**2+xi**3)])
            dN=np.array([-6*xi+6*xi**2, h*(1-4*xi+3*xi**2), 6*xi-6*xi**2, h*(-2*xi+3*xi**2)])/h
            ddN=np.array([-6+12*xi, h*(-4+6*xi), 6-12*xi, h*(-2+6*xi)])/h**2
            idx=slice(2*e,2*e+4)
            K[idx,idx]+=ww*interp(st,ei,x)*np.outer(ddN,ddN)
            M[idx,idx]+=ww*interp(st,mass,x)*np.outer(N,N)
            G[idx,idx]+=ww*T(x)*np.outer(dN,dN)
    M[-2,-2]+=mtip
    A=K+Om**2*G - (Om**2*M if plane=='in' else 0)
    A=A[2:,2:]; B=M[2:,2:]
    ev=sl.eigh(A,B,eigvals_only=True)[:nm]
    return np.sqrt(np.maximum(ev,0))
if __name__=='__main__':
    pass
def static_tip(L, r0, mtip, st, mass, ei, Om, g=9.81, ne=300):
    st=np.asarray(st)*L
    gp, w = np.polynomial.legendre.leggauss(6)
    nd=2*(ne+1); K=np.zeros((nd,nd)); G=np.zeros((nd,nd)); F=np.zeros(nd)
    xf=np.linspace(0,L,20001); mf=interp(st,mass,xf); f=mf*(r0+xf)
    cum=np.concatenate([[0],np.cumsum((f[1:]+f[:-1])/2*np.diff(xf))])
    T=lambda x: (np.interp(x,xf,cum[-1]-cum) + mtip*(r0+L))
    h=L/ne
    for e in range(ne):
        x0=e*h
        for gi,wi in zip(gp,w):
            xi=(gi+1)/2; x=x0+xi*h; ww=wi*h/2
            N=np.array([1-3*xi**2+2*xi**3, h*(xi-2*xi**2+xi**3), 3*xi**2-2*xi**3, h*(-xi**2+xi**3)])
            dN=np.array([-6*xi+6*xi**2, h*(1-4*xi+3*xi**2), 6*xi-6*xi**2, h*(-2*xi+3*xi**2)])/h
            ddN=np.array([-6+12*xi, h*(-4+6*xi), 6-12*xi, h*(-2+6*xi)])/h**2
            idx=slice(2*e,2*e+4)
            K[idx,idx]+=ww*interp(st,ei,x)*np.outer(ddN,ddN)
            G[idx,idx]+=ww*T(x)*np.outer(dN,dN)
            F[idx]+=ww*interp(st,mass,x)*g*N
    F[-2]+=mtip*g
    A=(K+Om**2*G)[2:,2:]; u=np.linalg.solve(A,F[2:]); return u[-2]
