#pragma once
//! \file The gallery as data: the sections of `depict demo` are JSON files (data/gallery/*.json,
//! described in docs/demo.md), each listing its items — the command lines that make a picture,
//! the outputs shown, the docs pictures they become. This file reads and checks them; the demo
//! (cmd_demo.cpp) runs them and gallery_page.cpp writes the page.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace depict::cli::gallery {

//! \brief A picture on the page: its card's title and the file (relative to the gallery).
struct Shown {
    std::string title, image;
};

//! \brief One entry of a section: commands, and what of their output is shown.
struct Item {
    std::string title, note, figure;
    //! Command lines (without "depict"), run in order through the CLI's parser. Empty for a
    //! Python item.
    std::vector<std::vector<std::string>> commands;
    bool window = false;  //!< needs a display (the studio): run as a process, under xvfb-run
    std::string python;   //!< a script whose JSON listing adds the items (title, image, code)
    std::string image;    //!< the picture shown; with frames > 1, frame_path(image, i, frames)
    int frames = 1;
    bool shown = true;  //!< false: the item makes an input of a later one
    std::vector<Shown> also;
    std::string sliding, strokes;  //!< render --report files summarised in the note
    //! Two folders whose files are compared byte for byte; the count goes into the note.
    std::string identical, identical_to;
    //! docs picture name (under docs/images) → the output it is (relative to the gallery).
    std::map<std::string, std::string> docs;
    std::string where;  //!< "FILE: items[K]", for messages
    //! A JSON file the item writes (relative to the gallery) before its commands run, its
    //! strings' variables expanded (a scene document naming the inputs): "write".
    std::string write_to;
    nlohmann::json write_json;
};

//! \brief A file put into the gallery before the section's items run.
struct Copy {
    std::string from, to;
};

struct Section {
    std::string id, title, intro, docs, chapter, file;
    std::vector<std::string> needs;  //!< sections whose outputs this one reads
    std::vector<std::string> clean;  //!< folders of the gallery emptied first
    std::vector<Copy> files;
    std::vector<Item> items;
    nlohmann::json table;  //!< a table the page computes ({"kind": "color-differences", …})
};

//! \brief A named input (a mesh, usually): the first of `files` that exists, else `otherwise`;
//! items that name an input with neither are left out.
struct Input {
    std::string name;
    std::vector<std::string> files;
    std::string otherwise, warn;
};

struct Gallery {
    std::vector<Input> inputs;
    std::vector<Section> sections;  //!< in the order of their files' names
    const Section* find(const std::string& id) const;
};

//! \brief The variables every gallery string may name besides the inputs.
const std::vector<std::string>& builtin_variables();

//! \brief Read DIR/inputs.json and every DIR/NNN-name.json. Every string's {variables} must be
//! known. \throw InputError naming the file and the JSON path of what is wrong.
Gallery load(const std::filesystem::path& dir);

//! \brief Values of the variables; an unavailable one makes expand() return nothing.
class Variables {
  public:
    void set(const std::string& name, std::string value) { values_[name] = std::move(value); }
    void set_unavailable(const std::string& name) { values_[name] = std::nullopt; }
    bool available(const std::string& name) const;
    //! \brief `text` with each {name} replaced ("{{" and "}}" are braces); nothing when it names an
    //! unavailable variable. \throw InputError for an unknown one.
    std::optional<std::string> expand(const std::string& text) const;

  private:
    std::map<std::string, std::optional<std::string>> values_;
};

// The page (gallery_page.cpp).

//! \brief A card: a picture, its title, the command (or code) that made it.
struct Card {
    std::string title, image, command, note, figure;
    std::vector<std::string> frames;  //!< an animation: the image cycles through these
    std::string video;                //!< the animation as a video (WebM), shown instead when made
};
//! \brief A section as shown: its cards, and what the run adds to its introduction.
struct PageSection {
    const Section* section = nullptr;
    std::string intro;   //!< the section's, its variables expanded
    std::string remark;  //!< what the run adds (pictures left out)
    std::vector<Card> cards;
};

//! \brief index.html: a table of contents, each section with its docs page and thesis chapter,
//! the cards with a copy button under each command, the machine and the time of the run.
std::string page(const std::vector<PageSection>& sections, const std::string& source_dir,
                 const std::string& made_on, double seconds);
//! \brief "Sliding per frame …" from a render --report of a pattern style ("" when unreadable).
std::string sliding_summary(const std::string& report);
//! \brief "Strokes per frame …" from a painterly render --report ("" when unreadable).
std::string stroke_summary(const std::string& report);
//! \brief The system, processor, cores and OpenGL renderer of this machine, in a line.
std::string machine_description();

}  // namespace depict::cli::gallery
