# Install/uninstall USER-PLANTCELL in a LAMMPS src/ tree for the traditional make build:
#   cp -r USER-PLANTCELL <lammps>/src/ && cd <lammps>/src && make yes-sph yes-molecule yes-user-plantcell
#   make mpi
# mode = 0/1/2 for uninstall/install/update

mode=$1
LC_ALL=C
export LC_ALL

action () {
  if (test $mode = 0) then
    rm -f ../$1
  elif (! cmp -s $1 ../$1) then
    cp $1 ..
    if (test $mode = 2) then
      echo "  updating src/$1"
    fi
  fi
}

if (test $mode = 1) then
  if (test ! -e ../pair_sph_taitwater.h || test ! -e ../bond_harmonic.h) then
    echo "USER-PLANTCELL needs the SPH and MOLECULE packages: make yes-sph yes-molecule first"
    exit 1
  fi
fi

for file in *.cpp *.h; do
  test -f ${file} && action $file
done

# numeric LAMMPS version (YYYYMMDD) from ../version.h, for plantcell_compat.h
version=$(sed -n 's/^#define LAMMPS_VERSION "\([0-9]*\) \([A-Za-z]*\) \([0-9]*\)"/\3 \2 \1/p' ../version.h \
  | awk '{ m = index("JanFebMarAprMayJunJulAugSepOctNovDec", $2); printf "%04d%02d%02d", $1, (m + 2) / 3, $3 }')
eigen=/usr/include/eigen3
test -n "$EIGEN3_INCLUDE_DIR" && eigen=$EIGEN3_INCLUDE_DIR

# what install adds to PKG_INC, and the pattern that removes it again
remove='s/-DPLANTCELL_LAMMPS_VERSION=[0-9]* -I[^ \t]* -std=c++17 //g'

if (test $mode = 1 || test $mode = 2) then
  if (test -e ../Makefile.package) then
    sed -i -e "$remove" ../Makefile.package
    sed -i -e 's|^PKG_INC =[ \t]*|&-DPLANTCELL_LAMMPS_VERSION='"$version"' -I'"$eigen"' -std=c++17 |' ../Makefile.package
  fi
elif (test $mode = 0) then
  if (test -e ../Makefile.package) then
    sed -i -e "$remove" ../Makefile.package
  fi
fi
