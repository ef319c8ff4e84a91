set terminal pngcairo size 1000,620 noenhanced font 'Sans,10'
set output 'docs/results/coil_failures.png'
set title 'Transmissibility along x with failed coils'
set xlabel 'frequency (Hz)'
set ylabel 'transmissibility |a_floater / a_stator| (dB)'
set grid xtics ytics mxtics mytics
set key outside right top
set datafile missing 'NaN'
set logscale x
set format x '%g'
plot 'docs/results/coil_failures.dat' index 0 using 1:2 with points pt 7 ps 0.8 title 'tones, nominal', \
     'docs/results/coil_failures.dat' index 1 using 1:2 with points pt 7 ps 0.8 title 'tones, coil 2 open', \
     'docs/results/coil_failures.dat' index 2 using 1:2 with points pt 7 ps 0.8 title 'tones, coil 3 open', \
     'docs/results/coil_failures.dat' index 3 using 1:2 with points pt 7 ps 0.8 title 'tones, coil 4 open', \
     'docs/results/coil_failures.dat' index 4 using 1:2 with points pt 7 ps 0.8 title 'tones, coil 5 open', \
     'docs/results/coil_failures.dat' index 5 using 1:2 with points pt 7 ps 0.8 title 'tones, coil 6 open', \
     'docs/results/coil_failures.dat' index 6 using 1:2 with points pt 7 ps 0.8 title 'tones, coil 7 open', \
     'docs/results/coil_failures.dat' index 7 using 1:2 with points pt 7 ps 0.8 title 'tones, coil 8 open', \
     'docs/results/coil_failures.dat' index 8 using 1:2 with points pt 7 ps 0.8 title 'tones, coils 1+2 open'
