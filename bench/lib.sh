# Shared by the bench scripts (sourced): statistics of repeated, interleaved timings.
# This VM's speed drifts by up to 2x over minutes, in phases: the runs of one repeat are
# seconds apart and see the same phase, so a ratio is taken per repeat and the median of
# those ratios reported (a ratio of medians would pair runs from different phases).

# The median of the numbers on standard input, one per line.
median() { sort -g | awk '{a[NR]=$1} END {if (NR % 2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }

# ratio_median "A1 A2 ..." "B1 B2 ...": the median over repeats of A_r / B_r.
ratio_median() {
  paste <(tr ' ' '\n' <<< "$1") <(tr ' ' '\n' <<< "$2") | awk 'NF == 2 && $2 != 0 { print $1 / $2 }' | median
}
