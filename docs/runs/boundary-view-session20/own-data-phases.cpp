// Does a streaming phase over a thread's own data slow down on distant cores, with no
// data shared? Two pinned threads, each: A (kick+drift over its own 5000 particles),
// barrier, B (a 1.5 MB read pass of its own, ~like the pairs' streaming), barrier, C
// (sums: 6 arrays written). Per-thread median us of A, B, C.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>
#include <algorithm>
#include <pthread.h>
#include <immintrin.h>
static void pin(int c){cpu_set_t s;CPU_ZERO(&s);CPU_SET(c,&s);pthread_setaffinity_np(pthread_self(),sizeof s,&s);}
struct alignas(64) Bar { std::atomic<int> count{0}; std::atomic<int> gen{0}; };
static Bar bar;
static int nthreads=2;
static void barrier(){ int g=bar.gen.load(std::memory_order_acquire); if(bar.count.fetch_add(1)+1==nthreads){bar.count.store(0); bar.gen.fetch_add(1,std::memory_order_release);} else while(bar.gen.load(std::memory_order_acquire)==g) _mm_pause(); }
int main(int argc,char**argv){
  nthreads = argc>1?atoi(argv[1]):2; const int steps=1500; const size_t n=5000, big=1500000/8;
  std::vector<std::vector<double>> med(nthreads*3);
  auto body=[&](int t){
    pin(t);
    std::vector<double> x(n),y(n),z(n),vx(n,1e-3),vy(n,1e-3),vz(n,1e-3),wx(n),wy(n),wz(n),fx(n,1),fy(n,1),fz(n,1),tx(n),ty(n),tz(n),im(n,1.0),rx(n),ry(n),rz(n);
    std::vector<double> pairs(big, 1.0), rows(n*6, 0.5);
    std::vector<double> ta, tb, tc; double sink=0;
    for(int s=0;s<steps;++s){
      auto t0=std::chrono::steady_clock::now();
      bool any=false;
      for(size_t i=0;i<n;++i){ vx[i]+=fx[i]*im[i]*1e-9; vy[i]+=fy[i]*im[i]*1e-9; vz[i]+=fz[i]*im[i]*1e-9; wx[i]+=tx[i]*1e-9; wy[i]+=ty[i]*1e-9; wz[i]+=tz[i]*1e-9;
        x[i]+=vx[i]*1e-9; y[i]+=vy[i]*1e-9; z[i]+=vz[i]*1e-9; double dx=x[i]-rx[i],dy=y[i]-ry[i],dz=z[i]-rz[i]; any|= dx*dx+dy*dy+dz*dz>1.0; }
      auto t1=std::chrono::steady_clock::now();
      barrier();
      auto t2=std::chrono::steady_clock::now();
      double acc=0; for(size_t k=0;k<big;++k) acc+=pairs[k]*1.0000001; for(size_t k=0;k<n*6;k+=6){ rows[k]+=acc*1e-20; }
      sink+=acc+any;
      auto t3=std::chrono::steady_clock::now();
      barrier();
      auto t4=std::chrono::steady_clock::now();
      for(size_t i=0;i<n;++i){ fx[i]=rows[6*i]; fy[i]=rows[6*i+1]; fz[i]=rows[6*i+2]; tx[i]=rows[6*i+3]; ty[i]=rows[6*i+4]; tz[i]=rows[6*i+5]; vx[i]+=fx[i]*im[i]*1e-9; vy[i]+=fy[i]*1e-9; vz[i]+=fz[i]*1e-9; wx[i]+=tx[i]*1e-9; wy[i]+=ty[i]*1e-9; wz[i]+=tz[i]*1e-9;}
      auto t5=std::chrono::steady_clock::now();
      if(s>=200){ ta.push_back(std::chrono::duration<double,std::micro>(t1-t0).count()); tb.push_back(std::chrono::duration<double,std::micro>(t3-t2).count()); tc.push_back(std::chrono::duration<double,std::micro>(t5-t4).count()); }
      barrier();
    }
    std::sort(ta.begin(),ta.end()); std::sort(tb.begin(),tb.end()); std::sort(tc.begin(),tc.end());
    printf("t%d A=%.2f B=%.1f C=%.2f%s\n", t, ta[ta.size()/2], tb[tb.size()/2], tc[tc.size()/2], sink==-1?"x":"");
  };
  std::vector<std::thread> th; for(int t=1;t<nthreads;++t) th.emplace_back(body,t); body(0); for(auto&x:th) x.join();
}
