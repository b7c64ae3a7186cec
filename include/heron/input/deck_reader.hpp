// The HERON 1 card deck (Table II; DECK-FORMAT.md): fixed 80-column cards in
// the report's imperial units. ReadDeck parses the cards into DeckCards (the
// Table II fields, unconverted), and ToCase is the only place where deck
// values are converted to SI.
#pragma once

#include <string>
#include <vector>

#include "heron/case/case.hpp"

namespace heron {

// One rotor block of a deck, in the deck's units (ft, lb, rad; deg for flap
// and lag). Lists keep the order of the cards.
struct DeckRotorCards {
  int line = 0;  // line of card 2, for messages
  double rpm = 0, radius_ft = 0, blades = 0, flap_hinge_ft = 0, lag_hinge_ft = 0, psi0_rad = 0;
  int M = 0, N = 0, IND = 0, KSF = 0, KSX = 0, K1 = 0, K2 = 0;
  std::string card3_where;  // "file:line:1-4" of M
  std::vector<double> r_over_R;
  double hub_ft[3] = {0, 0, 0};
  double theta0_rad = 0, phi0_rad = 0;
  double hub_velocity_ft_s[3] = {0, 0, 0};
  double theta_dot_rad_s = 0, phi_dot_rad_s = 0;
  // IND = 1: M samples each. IND = 2: cosines k = 0..K and sines k = 1..K.
  std::vector<double> flap_deg_cos, flap_deg_sin, lag_deg_cos, lag_deg_sin;
  std::vector<double> flap_deg_samples, lag_deg_samples;
  // Per station n: the same, for eta_N, eta_T (ft) and F_N, F_T (lb).
  struct Station {
    std::vector<double> etaN_ft_cos, etaN_ft_sin, etaT_ft_cos, etaT_ft_sin;
    std::vector<double> FN_lb_cos, FN_lb_sin, FT_lb_cos, FT_lb_sin;
    std::vector<double> etaN_ft_samples, etaT_ft_samples, FN_lb_samples, FT_lb_samples;
  };
  std::vector<Station> stations;
};

struct DeckCards {
  std::string file_name;
  std::string text;
  std::string title[3];
  int H = 0, J = 0;
  double c_ft_s = 0, rho_slug_ft3 = 0;
  std::vector<DeckRotorCards> rotors;
  struct ObserverCard {
    int line = 0;
    double x_ft = 0, y_ft = 0, z_ft = 0;
  };
  std::vector<ObserverCard> observers;
};

// Parses deck text; `file_name` is used in messages. Throws InputError.
DeckCards ParseDeck(const std::string& text, const std::string& file_name);

// Converts to SI (the only conversion of deck values) and validates.
Case ToCase(const DeckCards& cards);

// ParseDeck + ToCase on a file.
Case ReadDeck(const std::string& path);

// The whole text of an input file (decks and TOML cases). Throws InputError
// "PATH: cannot open: <reason>".
std::string ReadInputFile(const std::string& path);

}  // namespace heron
