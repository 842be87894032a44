#!/bin/bash
# summary of placement.sh OTHER rounds: by placement, medians of speed-up (this, other) and two/other
f=$1; t=${NEAR_NS:-150}
grep "^[0-9][0-9]:" $f | awk -v t=$t '{c = $6 < 1.4 ? "cosch" : ($2 < t && $3 < t ? "close" : ($2 >= t && $3 >= t ? "distant" : "mixed")); print c, $6, $9, $5/$8, $4/$7}' | sort -k1,1 | awk '
function med(a,n,  i,j,x){ for(i=1;i<=n;i++)for(j=i+1;j<=n;j++)if(a[j]<a[i]){x=a[i];a[i]=a[j];a[j]=x}; return n%2?a[(n+1)/2]:(a[n/2]+a[n/2+1])/2 }
{ k=$1; n[k]++; s[k,n[k]]=$2; o[k,n[k]]=$3; r[k,n[k]]=$4; q[k,n[k]]=$5 }
END { for (k in n) { m=n[k]; for(i=1;i<=m;i++){a[i]=s[k,i]}; ms=med(a,m); for(i=1;i<=m;i++){a[i]=o[k,i]}; mo=med(a,m); for(i=1;i<=m;i++){a[i]=r[k,i]}; mr=med(a,m); for(i=1;i<=m;i++){a[i]=q[k,i]}; mq=med(a,m);
  printf "%s rounds=%d speedup=%.3f other_speedup=%.3f two_over_other=%.4f one_over_other=%.4f\n", k, m, ms, mo, mr, mq } }'
