// What a sched_yield, a clock read and a pause cost on this machine (session 27):
//   g++ -O2 -o yield_cost yield_cost.cpp && ./yield_cost
#include <sched.h>
#include <chrono>
#include <cstdio>
#include <immintrin.h>
int main(){
  auto t0=std::chrono::steady_clock::now();
  for(int i=0;i<100000;i++) sched_yield();
  auto t1=std::chrono::steady_clock::now();
  for(int i=0;i<100000;i++) (void)std::chrono::steady_clock::now();
  auto t2=std::chrono::steady_clock::now();
  for(int i=0;i<1000000;i++) _mm_pause();
  auto t3=std::chrono::steady_clock::now();
  printf("yield %.0f ns clock %.0f ns pause %.1f ns\n", std::chrono::duration<double,std::nano>(t1-t0).count()/1e5, std::chrono::duration<double,std::nano>(t2-t1).count()/1e5, std::chrono::duration<double,std::nano>(t3-t2).count()/1e6);
}
