# Null distribution of the kurtosis estimate of a complex Gaussian envelope of N samples
# (|c|^2 exponential): mean, std against 2/sqrt(N), skewness (about 10/sqrt(N)) and the 1e-3,
# 1e-4 quantiles. Used to set envelope::kurtosis_threshold (rotorlab-signal). Run with numpy.
import numpy as np
rng=np.random.default_rng(1)
for N in [50,100,200,1000]:
    R=100000 if N<=200 else 20000
    z=(rng.standard_normal((R,N))+1j*rng.standard_normal((R,N)))/np.sqrt(2)
    z=z-z.mean(axis=1,keepdims=True)
    p=np.abs(z)**2
    K=(p**2).mean(1)/p.mean(1)**2-2
    s=K.std(); g=((K-K.mean())**3).mean()/s**3
    q=np.quantile(K,[0.999,0.9999])
    print(N, "mean",K.mean().round(4),"std",s.round(4),"2/sqrtN",(2/np.sqrt(N)).round(4),"skew",g.round(3),"skew*sqrtN",(g*np.sqrt(N)).round(2),"q999",q.round(3),"q999/sd",(q/(2/np.sqrt(N))).round(2))
