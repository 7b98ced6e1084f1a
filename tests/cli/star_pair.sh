#!/usr/bin/env bash
# Writes two N-vertex star polygons with a square hole (issue #13's memory blow-up: their exact NFP
# grows past 11 GB at N = 600; about 1 GB and 70 s at N = 200). Usage: star_pair.sh N OUT_A OUT_B
set -eu
star() {  # star N R_OUTER R_INNER
  awk -v n="$1" -v ro="$2" -v ri="$3" 'BEGIN{printf "{\"outer\": ["; for(i=0;i<n;i++){a=6.283185307179586*i/n; r=(i%2)?ri:ro; printf "%s[%.6f,%.6f]", (i?",":""), r*cos(a), r*sin(a)}; printf "], \"holes\": [[[-1,-1],[-1,1],[1,1],[1,-1]]]}\n"}'
}
star "$1" 40 30 > "$2"
star "$1" 20 15 > "$3"
